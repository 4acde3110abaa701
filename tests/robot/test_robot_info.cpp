// `robot info` and `robot check` as text: TORO's summary names the robot,
// its 27 joints (each with a row of the joint table), its links, feet and
// step limits; the check is one line; a missing folder or one without
// robot.toml is an input error naming it.

#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>
#include <string>

#include "../input_error_message.hpp"
#include "dcmstress/robot/robot_info.hpp"
#include "dcmstress/test/cli_runner.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;
using namespace dcmstress::robot;
using dcmstress::test::input_error_message;

TEST_CASE("robot info names TORO, its joints, feet and step limits", "[robot_info]") {
  const std::string text = robot_info_text("robots/toro");
  CHECK_THAT(text, StartsWith("TORO (robots/toro)\n"));
  CHECK_THAT(text, Contains("  URDF          robots/toro/toro.urdf\n"));
  CHECK_THAT(text, Contains("  total mass    76.40 kg\n"));
  CHECK_THAT(text, Contains("  joints        27 (q: 34, v: 33)\n"));
  CHECK_THAT(text, Contains("nominal stance: knee bend 0.850 rad, step width 0.226 m,"));
  CHECK_THAT(text, Contains("(DCM dz 0.947 m)"));
  CHECK_THAT(text, Contains("  feet          left l_foot 0.190 m x 0.095 m, right r_foot 0.190 m x 0.095 m; "
                            "virtual foot 0.100 m x 0.060 m\n"));
  CHECK_THAT(text, Contains("  step limits   +-0.200 m in x, +-0.150 m in y, at least 0.180 m between the feet\n"));
  CHECK_THAT(text, Contains("l_sole") && Contains("r_sole") && Contains("torso"));

  // The joint table: a header, then one row per joint, numbered 0 to 26 in the order of q.
  const std::size_t table = text.find("\n  joints (in the order of q)");
  REQUIRE(table != std::string::npos);
  std::istringstream rows(text.substr(table + 1));
  std::string line;
  std::getline(rows, line);
  int joints = 0;
  while (std::getline(rows, line)) {
    INFO(line);
    std::istringstream fields(line);
    int number = -1;
    std::string name;
    fields >> number >> name;
    CHECK(number == joints);
    CHECK_FALSE(name.empty());
    ++joints;
  }
  CHECK(joints == 27);
  CHECK_THAT(text, Contains("l_ankle_pitch") && Contains("r_knee"));
}

TEST_CASE("robot check is one line ending with the nominal stance found", "[robot_info]") {
  const std::string text = robot_check_text("robots/toro");
  CHECK(text == "robots/toro: OK (TORO, 27 joints, 76.40 kg, nominal stance found)\n");
  CHECK_THAT(text, EndsWith("nominal stance found)\n"));
}

TEST_CASE("a missing robot folder, or one without robot.toml, is an input error naming it", "[robot_info]") {
  CHECK(input_error_message([] { robot_info_text("robots/no-such-robot"); }) ==
        "robots/no-such-robot: no such robot folder (expected a folder with robot.toml and a URDF)");
  CHECK(input_error_message([] { robot_check_text("robots/no-such-robot"); }) ==
        "robots/no-such-robot: no such robot folder (expected a folder with robot.toml and a URDF)");
  const std::filesystem::path empty = dcmstress::test::scratch_dir() / "empty-robot";
  std::filesystem::create_directories(empty);
  CHECK_THAT(input_error_message([&] { robot_check_text(empty); }),
             Contains((empty / "robot.toml").string()) && Contains("every robot folder needs a robot.toml"));
}
