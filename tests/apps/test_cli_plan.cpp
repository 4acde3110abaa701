#include <catch2/catch.hpp>

#include <sstream>
#include <vector>

#include "dcmstress/test/cli_runner.hpp"

using dcmstress::test::run_cli;
using dcmstress::test::write_file;

namespace {

const std::string kTiming = " --t-ss 0.6 --t-ds 0.2 --dz 0.85";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    out.push_back(line);
  }
  return out;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) {
    out.push_back(cell);
  }
  return out;
}

/// Runs plan on a footstep file with the given text and expects exit 2, no
/// output, and a one-line message containing each of the fragments.
void expect_rejected(const std::string& file_text, const std::vector<std::string>& fragments,
                     const std::string& extra = kTiming) {
  const std::string file = write_file("steps.csv", file_text);
  const auto r = run_cli("plan --footsteps '" + file + "'" + extra);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  for (const auto& f : fragments) {
    CHECK_THAT(r.err, Catch::Contains(f));
  }
}

const std::string kGood = "side,x,y,yaw_deg\nR,0,-0.1,0\nL,0,0.1,0\nR,0.15,-0.1,0\nL,0.3,0.1,0\n";

}  // namespace

TEST_CASE("plan prints the reference of the shipped example as CSV") {
  const auto r = run_cli("plan --footsteps campaigns/footsteps-example.csv" + kTiming + " --dt 0.01");
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto rows = lines(r.out);
  REQUIRE(rows.size() == 1 + 501);  // 8 footsteps: 0.2 + 6 * 0.8 = 5.0 s
  CHECK(rows[0] == "t,phase,step,xi_x,xi_y,xi_z,v_x,v_y,v_z");
  CHECK(rows[1].rfind("0,DS,0,", 0) == 0);
  CHECK(rows[21].rfind("0.2,SS,1,", 0) == 0);
  CHECK(rows[81].rfind("0.8,DS,1,", 0) == 0);
  CHECK(rows[101].rfind("1,SS,2,", 0) == 0);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    REQUIRE(cells(rows[k]).size() == 9);
  }
  // The DCM comes to rest at the midpoint of the last two feet (0.75, 0, dz).
  const auto last = cells(rows.back());
  CHECK(last[1] == "DS");
  CHECK(last[2] == "6");
  CHECK(std::stod(last[3]) == Approx(0.75).margin(1e-9));
  CHECK(std::stod(last[4]) == Approx(0.0).margin(1e-9));
  CHECK(std::stod(last[5]) == Approx(0.85).margin(1e-9));
}

TEST_CASE("plan --help describes the command") {
  const auto r = run_cli("plan --help");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("--footsteps") && Catch::Contains("--t-ss") && Catch::Contains("--dt"));
}

TEST_CASE("plan rejects bad input with exit status 2 and one clear message") {
  SECTION("missing file") {
    const auto r = run_cli("plan --footsteps no/such/file.csv" + kTiming);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains("no/such/file.csv") && Catch::Contains("cannot open"));
  }
  SECTION("wrong header") { expect_rejected("foot,x,y,yaw\nR,0,-0.1,0\n", {"steps.csv:1:", "side,x,y,yaw_deg"}); }
  SECTION("non-numeric cell") {
    expect_rejected("side,x,y,yaw_deg\nR,0,-0.1,0\nL,0,zero,0\nR,0.15,-0.1,0\n",
                    {"steps.csv:3:", "column y", "'zero'"});
  }
  SECTION("negative durations") {
    expect_rejected(kGood, {"--t-ss", "> 0"}, " --t-ss -0.6 --t-ds 0.2 --dz 0.85");
    expect_rejected(kGood, {"--t-ds", "> 0"}, " --t-ss 0.6 --t-ds -0.2 --dz 0.85");
    expect_rejected(kGood, {"--dt", "> 0"}, kTiming + " --dt 0");
  }
  SECTION("fewer than 3 footsteps") {
    expect_rejected("side,x,y,yaw_deg\nR,0,-0.1,0\nL,0,0.1,0\n", {"steps.csv", "2 footsteps; at least 3"});
  }
  SECTION("sides that do not alternate") {
    expect_rejected("side,x,y,yaw_deg\nR,0,-0.1,0\nL,0,0.1,0\nL,0.15,0.1,0\n", {"steps.csv:4:", "alternate"});
  }
}
