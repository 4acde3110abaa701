#include "dcmstress/campaign/robot_assets.hpp"

#include <span>

#include <urdf_parser/urdf_parser.h>

#include "dcmstress/campaign/robot_model.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::campaign {
namespace {

dcm::ConvexPolygon polygon_of(const std::vector<Eigen::Vector2d>& vertices) {
  return dcm::ConvexPolygon::from_vertices(std::span<const Eigen::Vector2d>(vertices));
}

}  // namespace

RobotAssets load_robot_assets(const std::filesystem::path& robot_folder) {
  RobotConfig config = load_robot_config(robot_folder);
  model::Model model = build_robot_model(config);
  Eigen::VectorXd q_nominal = robot_nominal_stance(model, config);
  std::shared_ptr<const urdf::ModelInterface> urdf = urdf::parseURDFFile(config.urdf.string());
  if (!urdf) throw InputError(config.urdf.string() + ": the simulator could not parse this URDF");
  return RobotAssets{std::move(config), std::move(urdf), std::move(model), std::move(q_nominal)};
}

sim::SimConfig simulator_config(const RobotConfig& config) {
  sim::SimConfig sim;
  sim.foot_friction = config.sim.foot_friction;
  sim.ground_friction = config.sim.ground_friction;
  sim.foot_links = {config.feet.left.link, config.feet.right.link};
  sim.foot_foot_collision = config.sim.foot_foot_collision;
  sim.fall.pelvis_min_height = config.sim.fall_pelvis_min_height;
  sim.fall.com_max_distance_to_support = config.sim.fall_com_support_distance;
  return sim;
}

control::ControllerConfig controller_config(const RobotConfig& config, double t_ss, double t_ds,
                                            const control::Strategy& strategy) {
  control::ControllerConfig c;
  c.timing = dcm::Timing{t_ss, t_ds, config.stance.com_height};
  c.strategy = strategy;
  c.gains = config.controller;
  c.foot_polygons = {polygon_of(config.feet.left.polygon), polygon_of(config.feet.right.polygon)};
  c.virtual_foot = dcm::ConvexPolygon::rectangle(0.5 * config.feet.virtual_foot.x(), 0.5 * config.feet.virtual_foot.y());
  c.step_limits = dcm::StepLimits{config.step_limits.x, config.step_limits.y, config.step_limits.min_foot_distance};
  c.frames.left_sole = std::string(kLeftSoleFrame);
  c.frames.right_sole = std::string(kRightSoleFrame);
  c.frames.torso = config.torso_link;
  c.wrench.friction = 0.7 * config.sim.foot_friction * config.sim.ground_friction;
  return c;
}

}  // namespace dcmstress::campaign
