// The whole robot in Bullet's Featherstone engine, behind PhysicsBackend.

#include <memory>

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>

#include "bullet_contacts.hpp"
#include "bullet_convert.hpp"
#include "bullet_world.hpp"
#include "physics_backend.hpp"
#include "state_mapping.hpp"

namespace dcmstress::sim {
namespace {

class BulletBackend final : public PhysicsBackend {
 public:
  BulletBackend(const RobotDescription& robot, const SimConfig& config, const World& world,
                const std::vector<int>& foot_of_segment, int num_feet)
      : robot_(robot),
        config_(config),
        world_description_(world),
        foot_of_segment_(foot_of_segment),
        sensor_(num_feet) {}

  void reset(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) override {
    world_ = build_world(robot_, config_, world_description_, foot_of_segment_);
    write_state(robot_, q0, v0, *world_->body);
    world_->body->forwardKinematics(scratch_rot_, scratch_pos_);
    world_->body->updateCollisionObjectWorldTransforms(scratch_rot_, scratch_pos_);
    read_com_frames(*world_->body, X_W_com_);
  }

  void begin_step() override { sensor_.begin_step(); }

  int substep(double h, const Eigen::VectorXd& tau, std::span<const SegmentForce> forces) override {
    btMultiBody& body = *world_->body;
    for (int i = 0; i < tau.size(); ++i) body.addJointTorque(i, tau[i]);
    for (const SegmentForce& f : forces) {
      const Eigen::Vector3d tau_W = (f.p_W - X_W_com_[f.segment].translation()).cross(f.f_W);
      if (f.segment == 0) {
        body.addBaseForce(to_bt(f.f_W));
        body.addBaseTorque(to_bt(tau_W));
      } else {
        body.addLinkForce(f.segment - 1, to_bt(f.f_W));
        body.addLinkTorque(f.segment - 1, to_bt(tau_W));
      }
    }
    world_->world->stepSimulation(h, 0, h);
    body.forwardKinematics(scratch_rot_, scratch_pos_);
    read_com_frames(body, X_W_com_);
    sensor_.begin_substep();
    return accumulate_bullet_contacts(*world_->dispatcher, foot_of_segment_, sensor_);
  }

  void finish_step(double dt, const std::vector<Eigen::Vector3d>& p_W_foot,
                   std::vector<FootContact>& feet) const override {
    sensor_.finish(dt, p_W_foot, feet);
  }

  Eigen::Isometry3d X_W_segment(int s) const override {
    return X_W_com_[s] * robot_.segments[s].X_segment_com.inverse();
  }

  Eigen::Vector3d p_W_segment_com(int s) const override { return X_W_com_[s].translation(); }

  Eigen::Vector3d linear_momentum_W() const override {
    std::vector<Eigen::Vector3d> v_W_com;
    read_com_velocities(*world_->body, X_W_com_, v_W_com);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t s = 0; s < v_W_com.size(); ++s) p += robot_.segments[s].mass * v_W_com[s];
    return p;
  }

  void read_state(Eigen::VectorXd& q, Eigen::VectorXd& v) const override {
    sim::read_state(robot_, *world_->body, q, v);
  }

  int solver_fallbacks() const override {
    const auto* mlcp = dynamic_cast<const btMultiBodyMLCPConstraintSolver*>(world_->solver.get());
    return mlcp != nullptr ? mlcp->getNumFallbacks() : 0;
  }

 private:
  const RobotDescription& robot_;
  const SimConfig& config_;
  const World& world_description_;
  const std::vector<int>& foot_of_segment_;
  ContactSensor sensor_;
  std::unique_ptr<BulletWorld> world_;
  std::vector<Eigen::Isometry3d> X_W_com_;
  btAlignedObjectArray<btQuaternion> scratch_rot_;
  btAlignedObjectArray<btVector3> scratch_pos_;
};

}  // namespace

std::unique_ptr<PhysicsBackend> make_bullet_backend(const RobotDescription& robot, const SimConfig& config,
                                                    const World& world, const std::vector<int>& foot_of_segment,
                                                    int num_feet) {
  return std::make_unique<BulletBackend>(robot, config, world, foot_of_segment, num_feet);
}

}  // namespace dcmstress::sim
