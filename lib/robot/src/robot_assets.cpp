#include "dcmstress/robot/robot_assets.hpp"

#include <span>

#include <urdf_parser/urdf_parser.h>

#include "collision_meshes.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/robot/robot_model.hpp"
#include "foot_geometry.hpp"

namespace dcmstress::robot {
namespace {

dcm::ConvexPolygon polygon_of(const std::vector<Eigen::Vector2d>& vertices) {
  return dcm::ConvexPolygon::from_vertices(std::span<const Eigen::Vector2d>(vertices));
}

}  // namespace

RobotAssets load_robot_assets(const std::filesystem::path& robot_folder) {
  RobotConfig config = load_robot_config(robot_folder);
  model::Model model = build_robot_model(config);
  Eigen::VectorXd q_nominal = robot_nominal_stance(model, config);
  std::shared_ptr<const urdf::ModelInterface> urdf = urdf::parseURDF(read_urdf(config));
  if (!urdf) throw InputError(config.urdf.string() + ": the simulator could not parse this URDF");
  load_collision_meshes(*urdf, config);
  check_foot_geometry(*urdf, config);
  return RobotAssets{std::move(config), std::move(urdf), std::move(model), std::move(q_nominal)};
}

control::ControllerConfig controller_config(const RobotConfig& config, double t_ss, double t_ds,
                                            const control::Strategy& strategy) {
  control::ControllerConfig c;
  c.kind = config.controller_kind;
  c.qp = config.qp;
  c.assumed_latency = config.controller_latency;
  c.timing = dcm::Timing{t_ss, t_ds, config.stance.com_height};
  c.strategy = strategy;
  c.gains = config.controller;
  c.foot_polygons = {polygon_of(config.feet.left.polygon), polygon_of(config.feet.right.polygon)};
  c.virtual_foot =
      dcm::ConvexPolygon::rectangle(0.5 * config.feet.virtual_foot.x(), 0.5 * config.feet.virtual_foot.y());
  c.step_limits = config.step_limits;
  c.frames.left_sole = std::string(kLeftSoleFrame);
  c.frames.right_sole = std::string(kRightSoleFrame);
  c.frames.torso = config.torso_link;
  c.wrench.friction = 0.7 * config.sim.foot_friction * config.sim.ground_friction;
  return c;
}

}  // namespace dcmstress::robot
