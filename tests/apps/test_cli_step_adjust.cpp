#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "dcmstress/test/cli_runner.hpp"

using dcmstress::test::run_cli;
using dcmstress::test::write_file;

namespace {

const std::string kArgs = "step-adjust --footsteps campaigns/footsteps-example.csv --t-ss 0.6 --t-ds 0.2 --dz 0.85";

}  // namespace

TEST_CASE("step-adjust prints the push recovery solve as JSON") {
  // Single support of step 2 on the right foot (0.15, -0.1), 0.27 s in; a backward push.
  const auto r = run_cli(kArgs + " --time 1.27 --xi-err -0.05,0.02");
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["phase"] == "SS");
  CHECK(j["step"] == 2);
  CHECK(j["adjusted_footstep"] == 3);
  const double f = j["f_step"];
  CHECK((f > 0.0 && f < 1.0));
  for (int a = 0; a < 2; ++a) {
    const double err = j["xi_err"][a];
    const double ankle = j["xi_ankle"][a];
    const double step = j["xi_step"][a];
    const double dp = j["dp"][a];
    CHECK(ankle + step == Approx(err).margin(1e-15));
    CHECK(dp == Approx(step / f).margin(1e-12));
  }
  CHECK(double(j["xi_step"][0]) < -1e-3);
  CHECK(j["clamped"] == false);
  CHECK(double(j["p_adjusted"][0]) == Approx(0.3 + double(j["dp"][0])).margin(1e-12));
  CHECK(j["p_nominal"] == nlohmann::json({0.3, 0.1, 0.0}));
  CHECK(j["ankle_set"].size() == 4);
}

TEST_CASE("step-adjust in double support adjusts the footstep after next; clamps a large push") {
  const auto r = run_cli(kArgs + " --time 0.9 --xi-err 0.0,-0.3 --virtual-foot 0.1,0.06");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["phase"] == "DS");
  CHECK(j["step"] == 1);
  CHECK(j["adjusted_footstep"] == 3);
  CHECK(j["ankle_set"].size() == 4);  // two axis-aligned rectangles sum to a rectangle
  CHECK(j["clamped"] == true);
  // Footstep 3 (left) lands while footstep 2 (right, y = -0.1) stands: at least 0.18 m to its left.
  CHECK(double(j["p_adjusted"][1]) == Approx(-0.1 + 0.18).margin(1e-12));
}

TEST_CASE("step-adjust has nothing to adjust in the final double support") {
  const auto r = run_cli(kArgs + " --time 4.9 --xi-err 0.1,0.0");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["phase"] == "DS");
  CHECK(j["adjusted_footstep"].is_null());
  CHECK(j["p_adjusted"].is_null());
}

TEST_CASE("step-adjust rejects bad input with exit status 2 and one clear message") {
  const auto check = [](const std::string& args, const std::vector<std::string>& fragments) {
    const auto r = run_cli(args);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    for (const auto& f : fragments) {
      CHECK_THAT(r.err, Catch::Contains(f));
    }
  };
  check(kArgs + " --time 1.0 --xi-err 0.1", {"--xi-err", "two finite numbers"});
  check(kArgs + " --time 1.0 --xi-err 0.1,abc", {"--xi-err"});
  check(kArgs + " --time 9 --xi-err 0.1,0", {"--time", "allowed 0 to 5"});
  check(kArgs + " --time 1.0 --xi-err 0.1,0 --virtual-foot 0,0.06", {"--virtual-foot length"});
  check(kArgs + " --time 1.0 --xi-err 0.1,0 --min-foot-distance -1", {"--min-foot-distance"});
  check("step-adjust --footsteps campaigns/footsteps-example.csv --t-ss 0.6 --t-ds -0.2 --dz 0.85 --time 1 "
        "--xi-err 0,0",
        {"--t-ds"});
  const std::string bad = write_file("repeat.csv", "side,x,y,yaw_deg\nR,0,-0.1,0\nR,0,0.1,0\nL,0.1,0.1,0\n");
  check("step-adjust --footsteps '" + bad + "' --t-ss 0.6 --t-ds 0.2 --dz 0.85 --time 1 --xi-err 0,0",
        {"repeat.csv:3:", "alternate"});
  check("step-adjust --footsteps missing.csv --t-ss 0.6 --t-ds 0.2 --dz 0.85 --time 1 --xi-err 0,0",
        {"missing.csv", "cannot open"});
}
