#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "../input_error_message.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/model/urdf_loader.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress::model;
namespace test = dcmstress::test;
using dcmstress::test::input_error_message;

TEST_CASE("TORO has 27 joints in the shared depth-first, name-sorted order") {
  const Model model = test::load_toro_model();
  CHECK(model.n_joints() == 27);
  CHECK(model.nq() == 34);
  CHECK(model.nv() == 33);
  CHECK(model.bodies().front().name == "pelvis");
  // Pelvis children sorted by joint name: l_hip_roll < r_hip_roll < waist_yaw;
  // torso children: l_arm_j1 < neck_yaw < r_arm_j1.
  const std::vector<std::string> expected{"l_hip_roll",    "l_hip_pitch",   "l_hip_yaw",   "l_knee",    "l_ankle_roll",
                                          "l_ankle_pitch", "r_hip_roll",    "r_hip_pitch", "r_hip_yaw", "r_knee",
                                          "r_ankle_roll",  "r_ankle_pitch", "waist_yaw",   "l_arm_j1",  "l_arm_j2",
                                          "l_arm_j3",      "l_arm_j4",      "l_arm_j5",    "l_arm_j6",  "neck_yaw",
                                          "neck_pitch",    "r_arm_j1",      "r_arm_j2",    "r_arm_j3",  "r_arm_j4",
                                          "r_arm_j5",      "r_arm_j6"};
  CHECK(model.joint_names() == expected);
}

TEST_CASE("TORO weighs 76.4 kg") { CHECK(test::load_toro_model().total_mass() == Approx(76.4).margin(0.1)); }

TEST_CASE("joint limits come from the URDF, the left hip roll mirrors the right") {
  const Model model = test::load_toro_model();
  const JointLimits& knee = model.joint_limits()[static_cast<std::size_t>(*model.find_joint("l_knee"))];
  CHECK(knee.lower == Approx(0.2));
  CHECK(knee.upper == Approx(1.833));
  CHECK(knee.effort == Approx(165.0));
  CHECK(knee.velocity == Approx(3.07));
  const JointLimits& l_roll = model.joint_limits()[static_cast<std::size_t>(*model.find_joint("l_hip_roll"))];
  const JointLimits& r_roll = model.joint_limits()[static_cast<std::size_t>(*model.find_joint("r_hip_roll"))];
  CHECK(r_roll.lower == Approx(-1.571));
  CHECK(r_roll.upper == Approx(0.785));
  CHECK(l_roll.lower == Approx(-r_roll.upper));
  CHECK(l_roll.upper == Approx(-r_roll.lower));
}

TEST_CASE("every URDF link and every operational frame is a frame") {
  const Model model = test::load_toro_model();
  CHECK(model.frames().size() == 28 + 2);
  REQUIRE(model.find_frame("l_sole"));
  const Frame& sole = model.frames()[*model.find_frame("l_sole")];
  CHECK(model.bodies()[sole.body].name == "l_foot");
  CHECK(sole.X_body_frame.translation().isApprox(Eigen::Vector3d(0.04, 0.0, -0.08)));
  CHECK_FALSE(model.find_frame("no_such_frame"));
  CHECK_FALSE(model.find_joint("no_such_joint"));
}

namespace {

// A three-link arm on a floating base; `extra` is inserted before </robot>.
std::string small_urdf(const std::string& link1_inertial, const std::string& extra = "") {
  return R"(<robot name="small">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="link1">)" +
         link1_inertial + R"(</link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="link1"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="2"/>
  </joint>)" +
         extra + "\n</robot>";
}

const std::string kGoodInertial =
    R"(<inertial><origin xyz="0 0 0.2"/><mass value="1"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>)";

}  // namespace

TEST_CASE("a fixed joint merges its child link into the parent body") {
  const std::string fixed_tool = R"(
  <link name="tool"><inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="tool_mount" type="fixed"><parent link="link1"/><child link="tool"/><origin xyz="0 0 0.4"/></joint>)";
  const Model model = build_model_from_xml(small_urdf(kGoodInertial, fixed_tool), "small.urdf");
  REQUIRE(model.n_joints() == 1);
  REQUIRE(model.bodies().size() == 2);
  const Inertia& link1 = model.bodies()[1].inertia;
  CHECK(link1.mass == Approx(1.5));
  // CoM of 1 kg at z 0.2 and 0.5 kg at z 0.4: z = 0.8 / 3.
  CHECK(link1.p_B_com.z() == Approx(0.8 / 3.0));
  // ixx: 0.02 + 1 * (0.2 - 0.8/3)^2 + 0.001 + 0.5 * (0.4 - 0.8/3)^2
  const double d1 = 0.2 - 0.8 / 3.0;
  const double d2 = 0.4 - 0.8 / 3.0;
  CHECK(link1.I_com_B(0, 0) == Approx(0.02 + d1 * d1 + 0.001 + 0.5 * d2 * d2));
  CHECK(link1.I_com_B(2, 2) == Approx(0.011));
  REQUIRE(model.find_frame("tool"));
  const Frame& tool = model.frames()[*model.find_frame("tool")];
  CHECK(tool.body == 1);
  CHECK(tool.X_body_frame.translation().isApprox(Eigen::Vector3d(0.0, 0.0, 0.4)));
}

TEST_CASE("the joint order follows the joint names, not the order of the URDF elements") {
  const std::string joints_b_then_a = R"(<robot name="order">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="b_link"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="b2_link"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="a_link"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="zz_b2" type="continuous"><parent link="b_link"/><child link="b2_link"/><axis xyz="0 0 1"/></joint>
  <joint name="b" type="revolute"><parent link="base"/><child link="b_link"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="a" type="revolute"><parent link="base"/><child link="a_link"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
  const Model model = build_model_from_xml(joints_b_then_a, "order.urdf");
  CHECK(model.joint_names() == std::vector<std::string>{"a", "b", "zz_b2"});
  CHECK(model.bodies()[3].name == "b2_link");
  CHECK(model.bodies()[3].parent == 2);
  const JointLimits& continuous = model.joint_limits()[2];
  CHECK(std::isinf(continuous.lower));
  CHECK(std::isinf(continuous.upper));
}

TEST_CASE("malformed URDF is an InputError naming the file, the element and what is wrong") {
  using Catch::Matchers::Contains;
  SECTION("a joint names a missing link") {
    const std::string dangling = R"(
  <joint name="j2" type="revolute"><parent link="link1"/><child link="ghost"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
    CHECK_THAT(input_error_message([&] { build_model_from_xml(small_urdf(kGoodInertial, dangling), "bad.urdf"); }),
               Contains("bad.urdf") && Contains("ghost"));
  }
  SECTION("a non-positive mass") {
    const std::string zero_mass =
        R"(<inertial><mass value="0"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>)";
    CHECK_THAT(input_error_message([&] { build_model_from_xml(small_urdf(zero_mass), "bad.urdf"); }),
               Contains("bad.urdf") && Contains("link 'link1'") && Contains("mass") && Contains("not positive"));
  }
  SECTION("a non-positive-definite inertia") {
    const std::string flat =
        R"(<inertial><mass value="1"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="-0.02" iyz="0" izz="0.01"/></inertial>)";
    CHECK_THAT(input_error_message([&] { build_model_from_xml(small_urdf(flat), "bad.urdf"); }),
               Contains("bad.urdf") && Contains("link 'link1'") && Contains("not positive definite"));
  }
  SECTION("an inertia violating the triangle inequality") {
    const std::string needle =
        R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/></inertial>)";
    CHECK_THAT(input_error_message([&] { build_model_from_xml(small_urdf(needle), "bad.urdf"); }),
               Contains("link 'link1'") && Contains("triangle inequality"));
  }
  SECTION("an unsupported joint type") {
    const std::string slider = R"(
  <link name="slider_link"/>
  <joint name="slide" type="prismatic"><parent link="link1"/><child link="slider_link"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
    CHECK_THAT(input_error_message([&] { build_model_from_xml(small_urdf(kGoodInertial, slider), "bad.urdf"); }),
               Contains("joint 'slide'") && Contains("allowed: revolute, continuous, fixed"));
  }
  SECTION("not XML at all") {
    CHECK_THAT(input_error_message([&] { build_model_from_xml("<robot", "bad.urdf"); }),
               Contains("bad.urdf") && Contains("not a valid URDF"));
  }
  SECTION("a missing file") {
    CHECK_THAT(input_error_message([&] { build_model("robots/none/none.urdf"); }), Contains("robots/none/none.urdf"));
  }
  SECTION("an operational frame on a missing link") {
    const std::array<FrameSpec, 1> frames{FrameSpec{"l_sole", "l_foot", Eigen::Isometry3d::Identity()}};
    CHECK_THAT(input_error_message([&] { build_model_from_xml(small_urdf(kGoodInertial), "small.urdf", frames); }),
               Contains("small.urdf") && Contains("frame 'l_sole'") && Contains("link 'l_foot'"));
  }
  SECTION("an operational frame reusing a link name") {
    const std::array<FrameSpec, 1> frames{FrameSpec{"link1", "base", Eigen::Isometry3d::Identity()}};
    CHECK_THAT(input_error_message([&] { build_model_from_xml(small_urdf(kGoodInertial), "small.urdf", frames); }),
               Contains("frame name 'link1'") && Contains("already taken"));
  }
}
