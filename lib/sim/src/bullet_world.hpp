#pragma once
// One Bullet Featherstone world holding the robot and the static world
// (bullet_ground.hpp); built fresh for every episode (a reused world is not
// deterministic in Bullet 3.24).

#include <memory>
#include <vector>

#include "dcmstress/sim/sim_config.hpp"
#include "dcmstress/sim/world.hpp"
#include "robot_description.hpp"

class btBroadphaseInterface;
class btCollisionDispatcher;
class btCollisionObject;
class btCollisionShape;
class btDefaultCollisionConfiguration;
class btMLCPSolverInterface;
class btMultiBody;
class btMultiBodyConstraint;
class btMultiBodyConstraintSolver;
class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;

namespace dcmstress::sim {

struct BulletWorld {
  BulletWorld();
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  // Declaration order is destruction order reversed: the world goes first.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btMLCPSolverInterface> mlcp;  // only for ContactSolver::kMlcpDantzig
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> ground;  // the parts of the static world (bullet_ground.hpp)
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // one per segment
  std::vector<std::unique_ptr<btMultiBodyConstraint>> limits;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
};

/// `foot_of_segment[s]` >= 0 marks the segments that are feet (collision
/// groups: feet meet the ground and, if configured, each other; other links
/// meet only the ground). A compliant `world` is solved by sequential impulses
/// whatever config.solver (docs/bullet.md, pitfall 16); `world` must outlive
/// the result.
std::unique_ptr<BulletWorld> build_world(const RobotDescription& robot, const SimConfig& config, const World& world,
                                         const std::vector<int>& foot_of_segment);

}  // namespace dcmstress::sim
