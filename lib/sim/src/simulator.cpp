#include "dcmstress/sim/simulator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>

#include "bullet_convert.hpp"
#include "bullet_world.hpp"
#include "contact_sensing.hpp"
#include "dcmstress/input_error.hpp"
#include "fall_detection.hpp"
#include "robot_description.hpp"
#include "state_mapping.hpp"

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

/// A foot: its segment and its one box collision, in the foot link frame.
struct Foot {
  std::string link;
  int segment = 0;
  Eigen::Isometry3d X_link_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
};

Foot make_foot(const RobotDescription& robot, const std::string& link) {
  const auto it = robot.links.find(link);
  require(it != robot.links.end(), "foot_links", "'" + link + "' is not a link of the URDF");
  const std::vector<CollisionPrimitive>& shapes = robot.link_collisions.at(link);
  require(shapes.size() == 1 && shapes.front().kind == CollisionPrimitive::Kind::kBox, "foot_links",
          "foot link '" + link + "' must have exactly one <collision>, a box (the sole)");
  require(it->second.segment > 0, "foot_links", "foot link '" + link + "' is rigidly attached to the base");
  return Foot{link, it->second.segment, shapes.front().X_owner_shape, 0.5 * shapes.front().size};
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

}  // namespace

struct Simulator::Impl {
  Impl(const urdf::ModelInterface& urdf, SimConfig c)
      : config(validated(std::move(c))),
        robot(describe_robot(urdf)),
        feet(make_feet(robot, config)),
        foot_index(foot_of_segment(robot, feet)),
        sensor(foot_index, static_cast<int>(feet.size())) {
    const int n = static_cast<int>(robot.joint_names.size());
    effort.resize(n);
    for (int i = 0; i < n; ++i) effort[i] = robot.segments[i + 1].effort;
  }

  void rebuild(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
    world = build_world(robot, config, foot_index);
    write_state(robot, q0, v0, *world->body);
    world->body->forwardKinematics(scratch_rot, scratch_pos);
    world->body->updateCollisionObjectWorldTransforms(scratch_rot, scratch_pos);
    read_com_frames(*world->body, X_W_com);
    steps = 0;
    tau = Eigen::VectorXd::Zero(effort.size());
    forces.clear();
    fall.reset();
    contacts.assign(feet.size(), FootContact{});
  }

  Eigen::Isometry3d segment_pose(int s) const { return X_W_com[s] * robot.segments[s].X_segment_com.inverse(); }

  void apply_forces(double t0, double h) {
    for (const ActiveForce& a : forces) {
      const double begin = std::max(t0, a.force.t_start);
      const double end = std::min(t0 + h, a.force.t_start + a.force.duration);
      if (end <= begin) continue;
      const Eigen::Vector3d f_W = a.force.f_W * ((end - begin) / h);
      const Eigen::Vector3d p_W = segment_pose(a.segment) * a.p_segment;
      const Eigen::Vector3d tau_W = (p_W - X_W_com[a.segment].translation()).cross(f_W);
      if (a.segment == 0) {
        world->body->addBaseForce(to_bt(f_W));
        world->body->addBaseTorque(to_bt(tau_W));
      } else {
        world->body->addLinkForce(a.segment - 1, to_bt(f_W));
        world->body->addLinkTorque(a.segment - 1, to_bt(tau_W));
      }
    }
  }

  void step() {
    const double h = config.dt / config.substeps;
    sensor.begin_step();
    int touching = -1;
    for (int k = 0; k < config.substeps; ++k) {
      for (int i = 0; i < tau.size(); ++i) world->body->addJointTorque(i, tau[i]);
      apply_forces(steps * config.dt + k * h, h);
      world->world->stepSimulation(h, 0, h);
      world->body->forwardKinematics(scratch_rot, scratch_pos);
      read_com_frames(*world->body, X_W_com);
      const int segment = sensor.accumulate(*world->dispatcher, *world->ground);
      if (touching < 0) touching = segment;
    }
    ++steps;

    std::vector<Eigen::Vector3d> p_W_foot(feet.size());
    for (std::size_t f = 0; f < feet.size(); ++f) p_W_foot[f] = link_pose(feet[f].link).translation();
    sensor.finish(config.dt, p_W_foot, contacts);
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
      const Eigen::Isometry3d X_W_box = link_pose(feet[f].link) * feet[f].X_link_box;
      for (const double sx : {-1.0, 1.0}) {
        for (const double sy : {-1.0, 1.0}) {
          for (const double sz : {-1.0, 1.0}) {
            in.support_points.push_back(
                (X_W_box * Eigen::Vector3d(sx, sy, sz).cwiseProduct(feet[f].half_size)).head<2>());
          }
        }
      }
    }
    fall = check_fall(config.fall, in);
  }

  Eigen::Isometry3d link_pose(std::string_view link) const {
    const LinkPlacement& placement = robot.placement(link);
    return segment_pose(placement.segment) * placement.X_segment_link;
  }

  Eigen::Vector3d com() const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t s = 0; s < X_W_com.size(); ++s) sum += robot.segments[s].mass * X_W_com[s].translation();
    return sum / robot.total_mass;
  }

  SimConfig config;
  RobotDescription robot;
  std::vector<Foot> feet;
  std::vector<int> foot_index;  // per segment: its foot, -1 if it is none
  ContactSensor sensor;
  Eigen::VectorXd effort;
  std::unique_ptr<BulletWorld> world;
  std::vector<Eigen::Isometry3d> X_W_com;
  long steps = 0;
  Eigen::VectorXd tau;
  std::vector<ActiveForce> forces;
  std::optional<Fall> fall;
  std::vector<FootContact> contacts;
  btAlignedObjectArray<btQuaternion> scratch_rot;
  btAlignedObjectArray<btVector3> scratch_pos;
};

Simulator::Simulator(const urdf::ModelInterface& urdf, SimConfig config)
    : impl_(std::make_unique<Impl>(urdf, std::move(config))) {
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
  read_state(impl_->robot, *impl_->world->body, state.q, state.v);
  state.feet = impl_->contacts;
  return state;
}

double Simulator::time() const { return impl_->steps * impl_->config.dt; }

Eigen::Isometry3d Simulator::link_pose(std::string_view link) const { return impl_->link_pose(link); }

Eigen::Vector3d Simulator::p_W_com() const { return impl_->com(); }

Eigen::Vector3d Simulator::linear_momentum_W() const {
  std::vector<Eigen::Vector3d> v_W_com;
  read_com_velocities(*impl_->world->body, impl_->X_W_com, v_W_com);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t s = 0; s < v_W_com.size(); ++s) p += impl_->robot.segments[s].mass * v_W_com[s];
  return p;
}

const std::optional<Fall>& Simulator::fall() const { return impl_->fall; }

int Simulator::solver_fallbacks() const {
  const auto* mlcp = dynamic_cast<const btMultiBodyMLCPConstraintSolver*>(impl_->world->solver.get());
  return mlcp != nullptr ? mlcp->getNumFallbacks() : 0;
}

}  // namespace dcmstress::sim
