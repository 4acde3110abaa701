#include "dcmstress/robot/robot_model.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <system_error>

#include "dcmstress/input_error.hpp"
#include "dcmstress/io/input_limits.hpp"
#include "dcmstress/io/text_file.hpp"
#include "dcmstress/io/xml_outline.hpp"
#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/data.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/model/urdf_loader.hpp"

namespace dcmstress::robot {
namespace {

Eigen::Isometry3d sole_placement(const FootConfig& foot) {
  Eigen::Isometry3d X_foot_sole = Eigen::Isometry3d::Identity();
  X_foot_sole.translation() = foot.sole_offset;
  return X_foot_sole;
}

}  // namespace

std::string read_urdf(const RobotConfig& config) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(config.urdf, ec))
    throw InputError(config.file.string() + ": urdf: " + config.urdf.string() + ": no such URDF file");
  std::string xml = io::read_text_file(config.urdf, io::kUrdfLimits.max_bytes);
  io::check_xml_outline(xml, config.urdf, io::kUrdfLimits);
  return xml;
}

model::Model build_robot_model(const RobotConfig& config) {
  const model::Model urdf_model = model::build_model_from_xml(read_urdf(config), config.urdf.string());
  const auto check_link = [&](const FootConfig& foot, const char* key) {
    if (!urdf_model.find_frame(foot.link)) {
      throw InputError(config.file.string() + ": " + key + ": the URDF " + config.urdf.string() + " has no link '" +
                       foot.link + "'");
    }
  };
  check_link(config.feet.left, "feet.left.link");
  check_link(config.feet.right, "feet.right.link");
  if (!urdf_model.find_frame(config.torso_link)) {
    throw InputError(config.file.string() + ": controller.torso_link: the URDF " + config.urdf.string() +
                     " has no link '" + config.torso_link + "'");
  }
  const std::array<model::FrameSpec, 2> soles{
      model::FrameSpec{std::string(kLeftSoleFrame), config.feet.left.link, sole_placement(config.feet.left)},
      model::FrameSpec{std::string(kRightSoleFrame), config.feet.right.link, sole_placement(config.feet.right)}};
  return model::add_frames(urdf_model, soles, config.file.string());
}

model::StanceSpec stance_spec(const model::Model& model, const RobotConfig& config) {
  const auto joint = [&](const std::string& name, const std::string& key) {
    const auto index = model.find_joint(name);
    if (!index) {
      throw InputError(config.file.string() + ": " + key + ": the URDF " + config.urdf.string() +
                       " has no revolute or continuous joint '" + name + "'");
    }
    return *index;
  };
  model::StanceSpec spec;
  spec.left_sole = *model.find_frame(kLeftSoleFrame);
  spec.right_sole = *model.find_frame(kRightSoleFrame);
  spec.left_knee = joint(config.stance.left_knee, "stance.left_knee");
  spec.right_knee = joint(config.stance.right_knee, "stance.right_knee");
  spec.knee_bend = config.stance.knee_bend;
  spec.step_width = config.stance.step_width;
  for (const auto& [name, position] : config.stance.posture) {
    spec.posture.emplace_back(joint(name, "stance.posture." + name), position);
  }
  return spec;
}

Eigen::VectorXd robot_nominal_stance(const model::Model& model, const RobotConfig& config) {
  const std::string where = config.file.string() + ": [stance]: ";
  Eigen::VectorXd q;
  try {
    q = model::nominal_stance(model, stance_spec(model, config));
  } catch (const InputError& e) {
    throw InputError(where + e.what());
  }
  for (int k = 0; k < model.n_joints(); ++k) {
    const model::JointLimits& limits = model.joint_limits()[static_cast<std::size_t>(k)];
    if (q[7 + k] < limits.lower || q[7 + k] > limits.upper) {
      std::ostringstream msg;
      msg << where << "in the nominal stance joint '" << model.joint_names()[static_cast<std::size_t>(k)] << "' is at "
          << q[7 + k] << " rad, outside its limits [" << limits.lower << ", " << limits.upper
          << "] rad (change knee_bend or step_width)";
      throw InputError(msg.str());
    }
  }
  model::Data data(model);
  model::forward_kinematics(model, data, q);
  model::center_of_mass(model, data);
  if (std::abs(data.p_W_com.z() - config.stance.com_height) > kComHeightTolerance) {
    std::ostringstream msg;
    msg << where << "com_height " << config.stance.com_height << " m differs from the CoM height " << data.p_W_com.z()
        << " m of the nominal stance (knee_bend " << config.stance.knee_bend << " rad) by more than "
        << kComHeightTolerance << " m";
    throw InputError(msg.str());
  }
  return q;
}

}  // namespace dcmstress::robot
