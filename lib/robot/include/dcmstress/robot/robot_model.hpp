#pragma once
/// @file
/// The model and the nominal stance of a robot folder: its URDF plus the sole
/// frames and stance of its robot.toml.

#include <string>
#include <string_view>

#include <Eigen/Core>

#include "dcmstress/model/model.hpp"
#include "dcmstress/model/stance.hpp"
#include "dcmstress/robot/robot_config.hpp"

namespace dcmstress::robot {

/// Names of the sole frames that build_robot_model adds.
inline constexpr std::string_view kLeftSoleFrame = "l_sole";
inline constexpr std::string_view kRightSoleFrame = "r_sole";

/// m, largest allowed gap between stance.com_height and the CoM height of the nominal stance.
inline constexpr double kComHeightTolerance = 0.02;

/// The text of the folder's URDF, read within io::kUrdfLimits (size, nesting
/// depth, element count) and with its element structure checked
/// (io/xml_outline.hpp), so that urdfdom's recursive parser never sees a file
/// that could overflow its stack.
/// @throws dcmstress::InputError "urdf:line: ..." naming the limit or the malformed tag.
std::string read_urdf(const RobotConfig& config);

/// The URDF's model (read_urdf) with the frames l_sole and r_sole (feet.*.sole_offset,
/// axes of the foot link).
/// @throws dcmstress::InputError naming robot.toml and feet.left.link,
///   feet.right.link or controller.torso_link when the URDF has no such link,
///   and the URDF's own errors.
model::Model build_robot_model(const RobotConfig& config);

/// The stance of robot.toml on that model (sole frames, knee joints, knee bend, step width).
/// @throws dcmstress::InputError naming stance.left_knee or stance.right_knee
///   when the model has no such joint.
model::StanceSpec stance_spec(const model::Model& model, const RobotConfig& config);

/// The nominal stance q (model::nominal_stance), checked against robot.toml.
/// @throws dcmstress::InputError naming robot.toml and the [stance] key when
///   no stance is found, a joint would be outside its limits, or its CoM
///   height differs from stance.com_height by more than kComHeightTolerance.
Eigen::VectorXd robot_nominal_stance(const model::Model& model, const RobotConfig& config);

}  // namespace dcmstress::robot
