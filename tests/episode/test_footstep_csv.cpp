#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "dcmstress/episode/footstep_csv.hpp"
#include "dcmstress/input_error.hpp"

using dcmstress::InputError;
using dcmstress::dcm::Side;
using dcmstress::episode::parse_footstep_csv;
using dcmstress::episode::read_footstep_csv;

namespace {

dcmstress::dcm::FootstepPlan parse(const std::string& text) {
  std::istringstream in(text);
  return parse_footstep_csv(in, "steps.csv");
}

}  // namespace

TEST_CASE("a footstep file is read in order, yaw converted to radians") {
  const auto plan = parse("side,x,y,yaw_deg\r\nR, 0.0,-0.1,0\nleft,0.0,0.1,0\n\nr,0.15,-0.1,90\n");
  REQUIRE(plan.size() == 3);
  CHECK(plan[0].side == Side::Right);
  CHECK(plan[1].side == Side::Left);
  CHECK(plan[2].side == Side::Right);
  CHECK(plan[1].p_W == Eigen::Vector3d(0.0, 0.1, 0.0));
  CHECK(plan[2].p_W.x() == 0.15);
  CHECK(plan[2].yaw == Approx(std::numbers::pi / 2));
}

TEST_CASE("bad footstep files name the source, the line and the problem") {
  CHECK_THROWS_WITH(parse(""), Catch::Contains("steps.csv") && Catch::Contains("empty"));
  CHECK_THROWS_WITH(parse("side,x,y\nL,0,0\n"),
                    Catch::Contains("steps.csv:1:") && Catch::Contains("expected 'side,x,y,yaw_deg'"));
  CHECK_THROWS_WITH(parse("side,x,y,yaw_deg\nL,0,0.1,0\nR,abc,-0.1,0\nL,0.1,0.1,0\n"),
                    Catch::Contains("steps.csv:3:") && Catch::Contains("column x") && Catch::Contains("'abc'"));
  CHECK_THROWS_WITH(parse("side,x,y,yaw_deg\nL,0,0.1,0\nR,0,-0.1\nL,0.1,0.1,0\n"),
                    Catch::Contains("steps.csv:3:") && Catch::Contains("3 cells; expected 4"));
  CHECK_THROWS_WITH(parse("side,x,y,yaw_deg\nL,0,0.1,0\nX,0,-0.1,0\nL,0.1,0.1,0\n"),
                    Catch::Contains("steps.csv:3:") && Catch::Contains("allowed L, R, left, right"));
  CHECK_THROWS_WITH(parse("side,x,y,yaw_deg\nL,0,0.1,0\nR,0,-0.1,inf\nL,0.1,0.1,0\n"),
                    Catch::Contains("steps.csv:3:") && Catch::Contains("column yaw_deg"));
  CHECK_THROWS_WITH(parse("side,x,y,yaw_deg\nL,0,0.1,0\nR,0,-0.1,0\nR,0.1,-0.1,0\n"),
                    Catch::Contains("steps.csv:4:") && Catch::Contains("sides must alternate"));
  CHECK_THROWS_WITH(parse("side,x,y,yaw_deg\nL,0,0.1,0\nR,0,-0.1,0\n"),
                    Catch::Contains("steps.csv:") && Catch::Contains("2 footsteps; at least 3"));
  CHECK_THROWS_AS(parse("side,x,y,yaw_deg\nL,0,0.1,0\nR,0,-0.1,0,\nL,0.1,0.1,0\n"), InputError);
}

TEST_CASE("files: a missing one is an input error; the shipped examples read") {
  CHECK_THROWS_WITH(read_footstep_csv("no/such/steps.csv"),
                    Catch::Contains("no/such/steps.csv") && Catch::Contains("cannot open"));
  CHECK_THROWS_WITH(read_footstep_csv("campaigns"), Catch::Contains("is a directory"));
  for (const char* example : {"campaigns/footsteps-example.csv", "campaigns/footsteps-turn-left.csv"}) {
    const auto plan = read_footstep_csv(example);
    CHECK(plan.size() >= 3);
  }
  CHECK(read_footstep_csv("campaigns/footsteps-turn-left.csv")[11].yaw == Approx(72.0 * std::numbers::pi / 180.0));
}
