#include "dcmstress/sim/simulator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "body_error.hpp"
#include "dcmstress/input_error.hpp"
#include "fall_detection.hpp"
#include "physics_backend.hpp"
#include "robot_description.hpp"

namespace dcmstress::sim {
namespace {

void require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw InputError("SimConfig." + key + ": " + what);
}

SimConfig validated(SimConfig c) {
  require(c.dt > 0.0, "dt", "must be > 0 s, got " + std::to_string(c.dt));
  require(c.substeps >= 1, "substeps", "must be >= 1, got " + std::to_string(c.substeps));
  require(c.solver_iterations >= 1, "solver_iterations", "must be >= 1, got " + std::to_string(c.solver_iterations));
  require(c.global_cfm >= 0.0, "global_cfm", "must be >= 0");
  require(c.solver != ContactSolver::kMlcpDantzig || c.global_cfm >= 1e-9, "global_cfm",
          "the MLCP (Dantzig) solver needs >= 1e-9, else it falls back on redundant foot contacts");
  require(c.foot_friction >= 0.0, "foot_friction", "must be >= 0");
  require(c.ground_friction >= 0.0, "ground_friction", "must be >= 0");
  require(c.link_friction >= 0.0, "link_friction", "must be >= 0");
  require(!c.foot_links.empty(), "foot_links", "must name at least one foot link");
  return c;
}

/// A foot: its segment and the corners of its one collision (a box's, or a
/// mesh hull's vertices), in the foot link frame.
struct Foot {
  std::string link;
  int segment = 0;
  std::vector<Eigen::Vector3d> p_link_corners;
};

Foot make_foot(const RobotDescription& robot, const std::string& link) {
  const auto it = robot.links.find(link);
  require(it != robot.links.end(), "foot_links", "'" + link + "' is not a link of the URDF");
  const std::vector<CollisionPrimitive>& shapes = robot.link_collisions.at(link);
  const bool box = shapes.size() == 1 && shapes.front().kind == CollisionPrimitive::Kind::kBox;
  const bool hull = shapes.size() == 1 && shapes.front().kind == CollisionPrimitive::Kind::kHull;
  require(box || hull, "foot_links",
          "foot link '" + link + "' must have exactly one <collision>, a box or a mesh (the sole)");
  require(it->second.segment > 0, "foot_links", "foot link '" + link + "' is rigidly attached to the base");
  const CollisionPrimitive& shape = shapes.front();
  Foot foot{link, it->second.segment, {}};
  if (hull) {
    for (const Eigen::Vector3d& p : shape.vertices) foot.p_link_corners.push_back(shape.X_owner_shape * p);
    return foot;
  }
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      for (const double sz : {-1.0, 1.0}) {
        foot.p_link_corners.push_back(shape.X_owner_shape * Eigen::Vector3d(sx, sy, sz).cwiseProduct(0.5 * shape.size));
      }
    }
  }
  return foot;
}

struct ActiveForce {
  LinkForce force;
  int segment = 0;
  Eigen::Vector3d p_segment = Eigen::Vector3d::Zero();  // point of application, segment frame
};

std::vector<Foot> make_feet(const RobotDescription& robot, const SimConfig& config) {
  std::vector<Foot> feet;
  for (const std::string& link : config.foot_links) feet.push_back(make_foot(robot, link));
  return feet;
}

/// Index of the foot each segment belongs to, -1 for the other segments.
std::vector<int> foot_of_segment(const RobotDescription& robot, const std::vector<Foot>& feet) {
  std::vector<int> foot(robot.segments.size(), -1);
  for (std::size_t f = 0; f < feet.size(); ++f) {
    require(foot[feet[f].segment] < 0, "foot_links",
            "foot link '" + feet[f].link + "' shares its rigid body with another foot");
    foot[feet[f].segment] = static_cast<int>(f);
  }
  return foot;
}

World validated(World w) {
  validate(w);
  return w;
}

/// The URDF's robot with the body error applied.
RobotDescription simulated_robot(const urdf::ModelInterface& urdf, const CollisionMeshes& meshes,
                                 const BodyError& error) {
  validate(error);
  RobotDescription robot = describe_robot(urdf, meshes);
  if (error.payload_mass > 0.0 && robot.links.find(error.payload_link) == robot.links.end()) {
    throw InputError("BodyError.payload_link: '" + error.payload_link + "' is not a link of the URDF");
  }
  return apply_body_error(std::move(robot), error);
}

}  // namespace

struct Simulator::Impl {
  Impl(const urdf::ModelInterface& urdf, SimConfig c, World w, const BodyError& error)
      : config(validated(std::move(c))),
        world(validated(std::move(w))),
        robot(simulated_robot(urdf, config.meshes, error)),
        feet(make_feet(robot, config)),
        foot_index(foot_of_segment(robot, feet)),
        backend(make_backend(robot, config, world, foot_index, static_cast<int>(feet.size()))) {
    const int n = static_cast<int>(robot.joint_names.size());
    effort.resize(n);
    for (int i = 0; i < n; ++i) effort[i] = robot.segments[i + 1].effort;
  }

  static std::unique_ptr<PhysicsBackend> make_backend(const RobotDescription& robot, const SimConfig& config,
                                                      const World& world, const std::vector<int>& foot_index,
                                                      int num_feet) {
    switch (config.engine) {
      case EngineKind::kBullet: return make_bullet_backend(robot, config, world, foot_index, num_feet);
      case EngineKind::kMujoco: return make_mujoco_backend(robot, config, world, foot_index, num_feet);
      case EngineKind::kLip: break;
    }
    throw InputError("SimConfig.engine: '" + std::string(engine_name(config.engine)) +
                     "' is not a whole-body engine (allowed: bullet, mujoco)");
  }

  void rebuild(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
    backend->reset(q0, v0);
    steps = 0;
    tau = Eigen::VectorXd::Zero(effort.size());
    forces.clear();
    fall.reset();
    contacts.assign(feet.size(), FootContact{});
  }

  Eigen::Isometry3d segment_pose(int s) const { return backend->X_W_segment(s); }

  /// The forces acting over [t0, t0 + h), each scaled by the part of the
  /// substep its window overlaps.
  void active_forces(double t0, double h) {
    substep_forces.clear();
    for (const ActiveForce& a : forces) {
      const double begin = std::max(t0, a.force.t_start);
      const double end = std::min(t0 + h, a.force.t_start + a.force.duration);
      if (end <= begin) continue;
      substep_forces.push_back(
          SegmentForce{a.segment, a.force.f_W * ((end - begin) / h), segment_pose(a.segment) * a.p_segment});
    }
  }

  void step() {
    const double h = config.dt / config.substeps;
    backend->begin_step();
    int touching = -1;
    for (int k = 0; k < config.substeps; ++k) {
      active_forces(steps * config.dt + k * h, h);
      const int segment = backend->substep(h, tau, substep_forces);
      if (touching < 0) touching = segment;
    }
    ++steps;

    std::vector<Eigen::Vector3d> p_W_foot(feet.size());
    for (std::size_t f = 0; f < feet.size(); ++f) p_W_foot[f] = link_pose(feet[f].link).translation();
    backend->finish_step(config.dt, p_W_foot, contacts);
    if (!fall) detect_fall(touching);
  }

  void detect_fall(int touching_segment) {
    FallCheckInput in;
    in.t = steps * config.dt;
    if (touching_segment >= 0) in.touching_link = robot.segments[touching_segment].link;
    in.pelvis_height = segment_pose(0).translation().z();
    in.p_W_com_xy = com().head<2>();
    for (std::size_t f = 0; f < feet.size(); ++f) {
      if (!contacts[f].in_contact) continue;
      const Eigen::Isometry3d X_W_link = link_pose(feet[f].link);
      for (const Eigen::Vector3d& p : feet[f].p_link_corners) in.support_points.push_back((X_W_link * p).head<2>());
    }
    fall = check_fall(config.fall, in);
  }

  Eigen::Isometry3d link_pose(std::string_view link) const {
    const LinkPlacement& placement = robot.placement(link);
    return segment_pose(placement.segment) * placement.X_segment_link;
  }

  Eigen::Vector3d com() const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t s = 0; s < robot.segments.size(); ++s)
      sum += robot.segments[s].mass * backend->p_W_segment_com(static_cast<int>(s));
    return sum / robot.total_mass;
  }

  SimConfig config;
  World world;
  RobotDescription robot;
  std::vector<Foot> feet;
  std::vector<int> foot_index;  // per segment: its foot, -1 if it is none
  std::unique_ptr<PhysicsBackend> backend;
  Eigen::VectorXd effort;
  long steps = 0;
  Eigen::VectorXd tau;
  std::vector<ActiveForce> forces;
  std::vector<SegmentForce> substep_forces;  // capacity kept: no allocation once every force was active
  std::optional<Fall> fall;
  std::vector<FootContact> contacts;
};

Simulator::Simulator(const urdf::ModelInterface& urdf, SimConfig config, World world, BodyError error)
    : impl_(std::make_unique<Impl>(urdf, std::move(config), std::move(world), error)) {
  const int n = num_joints();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7 + n);
  q0[6] = 1.0;
  impl_->rebuild(q0, Eigen::VectorXd::Zero(6 + n));
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

const std::vector<std::string>& Simulator::joint_names() const { return impl_->robot.joint_names; }
int Simulator::num_joints() const { return static_cast<int>(impl_->robot.joint_names.size()); }
const SimConfig& Simulator::config() const { return impl_->config; }
const World& Simulator::world() const { return impl_->world; }
double Simulator::total_mass() const { return impl_->robot.total_mass; }

void Simulator::reset(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
  const int n = num_joints();
  if (q0.size() != 7 + n || v0.size() != 6 + n) {
    throw std::invalid_argument("Simulator::reset: q0 needs 7 + n = " + std::to_string(7 + n) +
                                " and v0 6 + n = " + std::to_string(6 + n) + " entries");
  }
  if (!(q0.segment<4>(3).norm() > 0.0)) throw std::invalid_argument("Simulator::reset: zero base quaternion");
  impl_->rebuild(q0, v0);
}

void Simulator::set_joint_torques(const Eigen::VectorXd& tau) {
  if (tau.size() != num_joints()) {
    throw std::invalid_argument("Simulator::set_joint_torques: needs " + std::to_string(num_joints()) + " torques");
  }
  impl_->tau = tau.cwiseMax(-impl_->effort).cwiseMin(impl_->effort);
}

const Eigen::VectorXd& Simulator::joint_torques() const { return impl_->tau; }

void Simulator::add_link_force(const LinkForce& force) {
  if (!(force.duration > 0.0)) {
    throw InputError("link force on '" + force.link + "': duration must be > 0 s, got " +
                     std::to_string(force.duration));
  }
  const LinkPlacement& placement = impl_->robot.placement(force.link);
  impl_->forces.push_back(ActiveForce{force, placement.segment, placement.X_segment_link * force.p_link});
}

void Simulator::step() { impl_->step(); }

RobotState Simulator::sense() const {
  RobotState state;
  state.t = time();
  impl_->backend->read_state(state.q, state.v);
  state.feet = impl_->contacts;
  return state;
}

double Simulator::time() const { return impl_->steps * impl_->config.dt; }

Eigen::Isometry3d Simulator::link_pose(std::string_view link) const { return impl_->link_pose(link); }

Eigen::Vector3d Simulator::p_W_com() const { return impl_->com(); }

Eigen::Vector3d Simulator::linear_momentum_W() const { return impl_->backend->linear_momentum_W(); }

const std::optional<Fall>& Simulator::fall() const { return impl_->fall; }

int Simulator::solver_fallbacks() const { return impl_->backend->solver_fallbacks(); }

}  // namespace dcmstress::sim
