#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../input_error_message.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/robot/robot_config.hpp"
#include "dcmstress/robot/robot_model.hpp"

using namespace dcmstress::robot;
using Catch::Matchers::Contains;
using dcmstress::test::input_error_message;

namespace {

const std::filesystem::path kToro = "robots/toro";

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// TORO's robot.toml with the first `from` replaced by `to` (which must occur).
std::string toro_toml_with(const std::string& from, const std::string& to) {
  std::string text = read(kToro / "robot.toml");
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// 1-based line of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

std::string parse_error(const std::string& text) {
  return input_error_message([&] { parse_robot_config(text, kToro / "robot.toml", kToro); });
}

}  // namespace

TEST_CASE("TORO's robot folder loads into plain structs") {
  const RobotConfig config = load_robot_config(kToro);
  CHECK(config.name == "TORO");
  CHECK(config.urdf == kToro / "toro.urdf");
  CHECK(config.feet.left.link == "l_foot");
  CHECK(config.feet.right.link == "r_foot");
  CHECK(config.feet.left.sole_offset.isApprox(Eigen::Vector3d(0.04, 0.0, -0.08)));
  REQUIRE(config.feet.left.polygon.size() == 4);
  CHECK(config.feet.left.polygon[0].isApprox(Eigen::Vector2d(0.095, 0.0475)));
  CHECK(config.feet.virtual_foot.isApprox(Eigen::Vector2d(0.10, 0.06)));
  CHECK(config.stance.knee_bend == Approx(0.85));
  CHECK(config.stance.com_height == Approx(0.947));
  CHECK(config.stance.step_width == Approx(0.226));
  CHECK(config.stance.left_knee == "l_knee");
  CHECK(config.stance.posture == std::vector<std::pair<std::string, double>>{{"l_arm_j4", 0.3}, {"r_arm_j4", 0.3}});
  CHECK(config.step_limits.max_dx == Approx(0.20));
  CHECK(config.step_limits.max_dy == Approx(0.15));
  CHECK(config.step_limits.min_foot_distance == Approx(0.18));
  CHECK(config.controller.k_xi.x() == Approx(3.0));
  CHECK(config.controller.swing_frequency == Approx(20.0));
  CHECK(config.controller.torso_frequency == Approx(10.0));
  CHECK(config.sim.ground_friction == Approx(0.9));
  CHECK(config.sim.foot_foot_collision);
  CHECK(config.sim.fall.pelvis_min_height == Approx(0.60));
  CHECK(config.sim.dt == 0.001);
  CHECK(config.sim.substeps == 1);
  CHECK(config.sim.solver == dcmstress::sim::ContactSolver::kMlcpDantzig);
}

TEST_CASE("robot.toml's simulator numerics are read when given and default when absent") {
  const auto parse = [](const std::string& text) { return parse_robot_config(text, kToro / "robot.toml", kToro); };
  std::string text = toro_toml_with("dt = 0.001", "dt = 0.0005");
  text.replace(text.find("substeps = 1"), 12, "substeps = 4");
  text.replace(text.find("solver = \"mlcp\""), 15, "solver = \"sequential-impulse\"");
  const RobotConfig given = parse(text);
  CHECK(given.sim.dt == 0.0005);
  CHECK(given.sim.substeps == 4);
  CHECK(given.sim.solver == dcmstress::sim::ContactSolver::kSequentialImpulse);

  std::string without = toro_toml_with("dt = 0.001", "");
  without.replace(without.find("substeps = 1"), 12, "");
  without.replace(without.find("solver = \"mlcp\""), 15, "");
  const RobotConfig defaults = parse(without);
  const dcmstress::sim::SimConfig fresh;
  CHECK(defaults.sim.dt == fresh.dt);
  CHECK(defaults.sim.substeps == fresh.substeps);
  CHECK(defaults.sim.solver == fresh.solver);
}

TEST_CASE("TORO's model gets its sole frames and its nominal stance from robot.toml") {
  const RobotConfig config = load_robot_config(kToro);
  const dcmstress::model::Model model = build_robot_model(config);
  CHECK(model.n_joints() == 27);
  const Eigen::VectorXd q = robot_nominal_stance(model, config);
  dcmstress::model::Data data(model);
  dcmstress::model::forward_kinematics(model, data, q);
  dcmstress::model::center_of_mass(model, data);
  const Eigen::Isometry3d X_W_lsole = dcmstress::model::frame_pose(model, data, *model.find_frame(kLeftSoleFrame));
  CHECK(X_W_lsole.translation().isApprox(Eigen::Vector3d(0.0, 0.113, 0.0), 1e-9));
  CHECK(data.p_W_com.z() == Approx(config.stance.com_height).margin(kComHeightTolerance));
}

TEST_CASE("robot.toml errors name the file, the line and the key") {
  const std::string file = (kToro / "robot.toml").string();
  SECTION("an unknown key, with the nearest valid one") {
    const std::string text = toro_toml_with("knee_bend = 0.85", "knee_bnd = 0.85");
    CHECK_THAT(parse_error(text),
               Contains(file + ":" + std::to_string(line_of(text, "knee_bnd")) + ": stance.knee_bnd") &&
                   Contains("unknown key") && Contains("did you mean 'knee_bend'"));
  }
  SECTION("an unknown table") {
    CHECK_THAT(parse_error(toro_toml_with("[sim]", "[simulation]")),
               Contains("simulation: unknown key") && Contains("did you mean 'sim'"));
  }
  SECTION("a missing key") {
    CHECK_THAT(parse_error(toro_toml_with("k_xi = 3.0", "")), Contains("controller.k_xi: missing key"));
  }
  SECTION("a wrong type") {
    const std::string text = toro_toml_with("step_width = 0.226", "step_width = \"wide\"");
    CHECK_THAT(parse_error(text), Contains(file + ":" + std::to_string(line_of(text, "step_width =")) +
                                           ": stance.step_width: expected a number") &&
                                      Contains("got a string"));
  }
  SECTION("a posture angle that is not a number") {
    CHECK_THAT(parse_error(toro_toml_with("l_arm_j4 = 0.3", "l_arm_j4 = \"bent\"")),
               Contains("stance.posture.l_arm_j4: expected a number"));
  }
  SECTION("a boolean given as a number") {
    CHECK_THAT(parse_error(toro_toml_with("foot_foot_collision = true", "foot_foot_collision = 1")),
               Contains("sim.foot_foot_collision: expected a boolean"));
  }
  SECTION("simulator numerics out of range or unknown") {
    CHECK_THAT(parse_error(toro_toml_with("dt = 0.001", "dt = 0.01")),
               Contains("sim.dt: 0.01 is out of range") && Contains("0.002] s"));
    CHECK_THAT(parse_error(toro_toml_with("substeps = 1", "substeps = 1.5")), Contains("sim.substeps"));
    CHECK_THAT(parse_error(toro_toml_with("substeps = 1", "substeps = 0")), Contains("sim.substeps"));
    CHECK_THAT(parse_error(toro_toml_with("solver = \"mlcp\"", "solver = \"pgs\"")),
               Contains("sim.solver: 'pgs' is not a contact solver (allowed: mlcp, sequential-impulse)"));
  }
  SECTION("a value out of range") {
    CHECK_THAT(parse_error(toro_toml_with("k_xi = 3.0", "k_xi = -3.0")),
               Contains("controller.k_xi: -3 is out of range") && Contains("(0, 20] 1/s"));
  }
  SECTION("a vector of the wrong length") {
    CHECK_THAT(parse_error(toro_toml_with("virtual_foot = [0.10, 0.06]", "virtual_foot = [0.10]")),
               Contains("feet.virtual_foot: expected an array of 2 numbers"));
  }
  SECTION("a foot polygon that is not convex and counter-clockwise around the sole origin") {
    const std::string clockwise = "polygon = [[0.095, 0.0475], [0.095, -0.0475], [-0.095, -0.0475], [-0.095, 0.0475]]";
    CHECK_THAT(parse_error(toro_toml_with(
                   "polygon = [[0.095, 0.0475], [-0.095, 0.0475], [-0.095, -0.0475], [0.095, -0.0475]]", clockwise)),
               Contains("feet.left.polygon") && Contains("convex"));
  }
  SECTION("a URDF file that does not exist") {
    CHECK_THAT(parse_error(toro_toml_with("urdf = \"toro.urdf\"", "urdf = \"toro2.urdf\"")),
               Contains(file + ":") && Contains("urdf: no such file robots/toro/toro2.urdf"));
  }
  SECTION("a TOML syntax error") {
    CHECK_THAT(parse_error(toro_toml_with("k_xi = 3.0", "k_xi = = 3.0")),
               Contains(file + ":") && Contains("TOML syntax error"));
  }
  SECTION("no robot folder") {
    CHECK_THAT(input_error_message([] { load_robot_config("robots/no_such_robot"); }),
               Contains("robots/no_such_robot: no such robot folder"));
  }
}

TEST_CASE("robot.toml names checked against the URDF are errors naming the key") {
  const std::filesystem::path file = kToro / "robot.toml";
  SECTION("an unknown torso link") {
    const RobotConfig config =
        parse_robot_config(toro_toml_with("torso_link = \"torso\"", "torso_link = \"chest\""), file, kToro);
    CHECK_THAT(input_error_message([&] { build_robot_model(config); }),
               Contains(file.string()) && Contains("controller.torso_link") && Contains("no link 'chest'"));
  }
  SECTION("an unknown foot link") {
    const RobotConfig config = parse_robot_config(toro_toml_with("link = \"l_foot\"", "link = \"l_fot\""), file, kToro);
    CHECK_THAT(input_error_message([&] { build_robot_model(config); }),
               Contains(file.string()) && Contains("feet.left.link") && Contains("no link 'l_fot'"));
  }
  SECTION("an unknown knee joint") {
    const RobotConfig config =
        parse_robot_config(toro_toml_with("right_knee = \"r_knee\"", "right_knee = \"r_kne\""), file, kToro);
    const auto model = build_robot_model(config);
    CHECK_THAT(input_error_message([&] { robot_nominal_stance(model, config); }),
               Contains("stance.right_knee") && Contains("'r_kne'"));
  }
  SECTION("an unknown posture joint") {
    const RobotConfig config = parse_robot_config(toro_toml_with("r_arm_j4 = 0.3", "r_arm_j9 = 0.3"), file, kToro);
    const auto model = build_robot_model(config);
    CHECK_THAT(input_error_message([&] { robot_nominal_stance(model, config); }),
               Contains("stance.posture.r_arm_j9") && Contains("no revolute or continuous joint 'r_arm_j9'"));
  }
  SECTION("a DCM height far from the stance's CoM height") {
    const RobotConfig config =
        parse_robot_config(toro_toml_with("com_height = 0.947", "com_height = 0.99"), file, kToro);
    const auto model = build_robot_model(config);
    CHECK_THAT(input_error_message([&] { robot_nominal_stance(model, config); }),
               Contains("[stance]") && Contains("com_height 0.99 m differs"));
  }
  SECTION("a stance outside the joint limits") {
    const RobotConfig config = parse_robot_config(toro_toml_with("knee_bend = 0.85", "knee_bend = 0.1"), file, kToro);
    const auto model = build_robot_model(config);
    CHECK_THAT(input_error_message([&] { robot_nominal_stance(model, config); }),
               Contains("[stance]") && Contains("joint 'l_knee'") && Contains("outside its limits"));
  }
}

TEST_CASE("a second robot is a folder: another URDF and robot.toml load with no code change") {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "dcmstress_test_second_robot";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  // TORO with other foot link names and a hand attached by a fixed joint.
  std::string urdf = read(kToro / "toro.urdf");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\"l_foot\"", "\"left_sole_plate\""},
                                 {"\"r_foot\"", "\"right_sole_plate\""}}) {
    for (auto at = urdf.find(from); at != std::string::npos; at = urdf.find(from, at + to.size())) {
      urdf.replace(at, from.size(), to);
    }
  }
  urdf.replace(urdf.rfind("</robot>"), 8, R"(<link name="l_hand"><inertial><mass value="0.3"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="l_hand_mount" type="fixed"><parent link="l_arm_link6"/><child link="l_hand"/><origin xyz="0 0 -0.1"/></joint>
</robot>)");
  std::ofstream(folder / "other.urdf") << urdf;
  std::string toml = read(kToro / "robot.toml");
  toml.replace(toml.find("toro.urdf"), 9, "other.urdf");
  toml.replace(toml.find("\"l_foot\""), 8, "\"left_sole_plate\"");
  toml.replace(toml.find("\"r_foot\""), 8, "\"right_sole_plate\"");
  std::ofstream(folder / "robot.toml") << toml;

  const RobotConfig config = load_robot_config(folder);
  const dcmstress::model::Model model = build_robot_model(config);
  CHECK(config.urdf == folder / "other.urdf");
  CHECK(model.n_joints() == 27);
  CHECK(model.total_mass() == Approx(76.7));
  CHECK(robot_nominal_stance(model, config).size() == model.nq());
  std::filesystem::remove_all(folder);
}

TEST_CASE("robot.toml's [controller] kind and qp table: defaults, values, errors naming the key") {
  const std::string file = (kToro / "robot.toml").string();
  const RobotConfig toro = parse_robot_config(read(kToro / "robot.toml"), file, kToro);
  CHECK(toro.controller_kind == dcmstress::control::WholeBodyKind::InverseDynamics);
  CHECK(toro.qp.torque_fraction == 0.8);

  const std::string with_qp = toro_toml_with(
      "torso_link = \"torso\"",
      "kind = \"qp\"\nqp = { torque_fraction = 0.7, cop_margin = 0.015, k_i_z = 1.5 }\ntorso_link = \"torso\"");
  const RobotConfig qp = parse_robot_config(with_qp, file, kToro);
  CHECK(qp.controller_kind == dcmstress::control::WholeBodyKind::Qp);
  CHECK(qp.qp.torque_fraction == 0.7);
  CHECK(qp.qp.cop_margin == 0.015);
  CHECK(qp.qp.k_i_z == 1.5);
  CHECK(qp.qp.saturated_cop_margin == 0.005);  // the default, below cop_margin
  CHECK(toro.controller_latency == 0.0);
  CHECK(parse_robot_config(toro_toml_with("torso_link = \"torso\"", "latency = 0.02\ntorso_link = \"torso\""), file,
                           kToro)
            .controller_latency == 0.02);

  SECTION("an unknown controller") {
    const std::string text = toro_toml_with("torso_link = \"torso\"", "kind = \"mpc\"\ntorso_link = \"torso\"");
    CHECK_THAT(parse_error(text),
               Contains(file + ":" + std::to_string(line_of(text, "kind =")) + ": controller.kind") &&
                   Contains("'mpc' is not a whole-body controller (allowed: inverse-dynamics, qp)"));
  }
  SECTION("an unknown qp key") {
    CHECK_THAT(parse_error(toro_toml_with("torso_link = \"torso\"", "qp = { torque = 0.7 }\ntorso_link = \"torso\"")),
               Contains("controller.qp.torque: unknown key"));
  }
  SECTION("a CoP margin as wide as the sole") {
    CHECK_THAT(parse_error(
                   toro_toml_with("torso_link = \"torso\"", "qp = { cop_margin = 0.05 }\ntorso_link = \"torso\"")),
               Contains("controller.qp.cop_margin: must be less than the sole's 0.0475"));
  }
  SECTION("a saturated margin above the margin") {
    CHECK_THAT(parse_error(
                   toro_toml_with("torso_link = \"torso\"",
                                  "qp = { cop_margin = 0.01, saturated_cop_margin = 0.02 }\ntorso_link = \"torso\"")),
               Contains("controller.qp.saturated_cop_margin: must not exceed cop_margin"));
  }
  SECTION("a latency beyond 0.1 s") {
    CHECK_THAT(parse_error(toro_toml_with("torso_link = \"torso\"", "latency = 0.5\ntorso_link = \"torso\"")),
               Contains("controller.latency"));
  }
  SECTION("a torque fraction of 0") {
    CHECK_THAT(parse_error(
                   toro_toml_with("torso_link = \"torso\"", "qp = { torque_fraction = 0 }\ntorso_link = \"torso\"")),
               Contains("controller.qp.torque_fraction"));
  }
}
