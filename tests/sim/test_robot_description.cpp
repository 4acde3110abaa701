// URDF -> rigid segments: fixed joints lumped, principal CoM frames, errors.

#include <catch2/catch.hpp>

#include <string>

#include "robot_description.hpp"
#include "urdf_fixture.hpp"

using namespace dcmstress::sim;
using dcmstress::sim::test::input_error_message;
using dcmstress::sim::test::kMiniBiped;
using dcmstress::sim::test::load_urdf;
using dcmstress::sim::test::parse_urdf;

namespace {

/// A one-joint robot whose joint and child link are given as XML.
std::string one_joint_robot(const std::string& joint, const std::string& child_body) {
  return R"(<robot name="probe"><link name="pelvis"><inertial><mass value="1"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)" +
         joint + R"(<link name="leg">)" + child_body + "</link></robot>";
}

const std::string kLegBody = R"(<inertial><mass value="1"/>
  <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";

}  // namespace

TEST_CASE("fixed children are lumped into their moving parent", "[sim][robot_description]") {
  const RobotDescription robot = describe_robot(*load_urdf(kMiniBiped));
  REQUIRE(robot.segments.size() == 7);
  CHECK(robot.segments[0].link == "pelvis");
  CHECK(robot.segments[0].mass == Approx(12.0));  // pelvis 10 + head 2
  CHECK(robot.placement("head").segment == 0);
  CHECK(robot.placement("l_sole").segment == robot.placement("l_foot").segment);
  CHECK(robot.placement("l_sole").X_segment_link.translation().isApprox(Eigen::Vector3d(0.04, 0.0, -0.08)));
  CHECK(robot.segments[0].shapes.size() == 2);  // pelvis box and head sphere
}

TEST_CASE("segment CoM frames are principal axes that reproduce the inertia", "[sim][robot_description]") {
  const RobotDescription robot = describe_robot(*load_urdf(kMiniBiped));
  const Segment& thigh = robot.segments[robot.placement("l_thigh").segment];
  const Eigen::Matrix3d R = thigh.X_segment_com.linear();
  CHECK((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  CHECK(R.determinant() == Approx(1.0));
  Eigen::Matrix3d I_expected;
  I_expected << 0.04, 0.001, 0, 0.001, 0.04, 0, 0, 0, 0.005;
  const Eigen::Matrix3d I = R * thigh.principal_inertia.asDiagonal() * R.transpose();
  CHECK((I - I_expected).norm() < 1e-12);
  CHECK(thigh.X_segment_com.translation().isApprox(Eigen::Vector3d(0.005, 0.0, -0.2)));
}

TEST_CASE("URDFs the simulator cannot represent are rejected by name", "[sim][robot_description]") {
  const std::string prismatic = R"(<joint name="slide" type="prismatic"><parent link="pelvis"/><child link="leg"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="1" effort="10" velocity="1"/></joint>)";
  CHECK_THAT(input_error_message([&] { describe_robot(*parse_urdf(one_joint_robot(prismatic, kLegBody))); }),
             Catch::Contains("joint 'slide'") && Catch::Contains("revolute"));

  const std::string revolute = R"(<joint name="hip" type="revolute"><parent link="pelvis"/><child link="leg"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>)";
  CHECK_THAT(input_error_message([&] { describe_robot(*parse_urdf(one_joint_robot(revolute, ""))); }),
             Catch::Contains("link 'leg'") && Catch::Contains("mass"));

  // A mesh whose vertices were not read (lib/robot reads them; test_mesh_collider.cpp).
  const std::string mesh = kLegBody + R"(<collision><geometry><mesh filename="leg.stl"/></geometry></collision>)";
  CHECK_THAT(input_error_message([&] { describe_robot(*parse_urdf(one_joint_robot(revolute, mesh))); }),
             Catch::Contains("link 'leg'") && Catch::Contains("mesh 'leg.stl'") && Catch::Contains("not given"));

  const std::string no_effort = R"(<joint name="spin" type="continuous"><parent link="pelvis"/><child link="leg"/>
    <axis xyz="0 0 1"/></joint>)";
  CHECK_THAT(input_error_message([&] { describe_robot(*parse_urdf(one_joint_robot(no_effort, kLegBody))); }),
             Catch::Contains("joint 'spin'") && Catch::Contains("effort"));
}
