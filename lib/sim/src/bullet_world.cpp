#include "bullet_world.hpp"

#include <mutex>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>
#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>

#include "bullet_convert.hpp"
#include "bullet_ground.hpp"

namespace dcmstress::sim {
namespace {

// Collision groups: robot links meet only the ground; feet meet the ground and,
// when configured, each other.
constexpr int kGroundGroup = 1 << 10;
constexpr int kLinkGroup = 1 << 11;
constexpr int kFootGroup = 1 << 12;
constexpr int kInertGroup = 1 << 13;   // colliders of bodies without collision shapes: they meet nothing
constexpr double kInertRadius = 1e-3;  // m

constexpr double kShapeMargin = 0.002;  // m; boxes and cylinders keep their outer size

/// btDantzigSolver whose solves never overlap, in any world of the process:
/// Bullet 3.24's btSolveDantzigLCP keeps its failure flag in the global
/// `s_error` (docs/bullet.md, pitfall 15).
class SerializedDantzigSolver final : public btDantzigSolver {
 public:
  bool solveMLCP(const btMatrixXu& A, const btVectorXu& b, btVectorXu& x, const btVectorXu& lo, const btVectorXu& hi,
                 const btAlignedObjectArray<int>& limitDependency, int numIterations, bool useSparsity) override {
    static std::mutex mutex;
    const std::lock_guard lock(mutex);
    return btDantzigSolver::solveMLCP(A, b, x, lo, hi, limitDependency, numIterations, useSparsity);
  }
};

btCollisionShape* make_primitive(const CollisionPrimitive& p, std::vector<std::unique_ptr<btCollisionShape>>& shapes) {
  std::unique_ptr<btConvexInternalShape> shape;
  switch (p.kind) {
    case CollisionPrimitive::Kind::kBox:
      shape = std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(0.5 * p.size)));
      break;
    case CollisionPrimitive::Kind::kCylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(p.size.x(), p.size.x(), 0.5 * p.size.y()));
      break;
    case CollisionPrimitive::Kind::kSphere: shape = std::make_unique<btSphereShape>(p.size.x()); break;
    case CollisionPrimitive::Kind::kHull: {
      auto hull = std::make_unique<btConvexHullShape>(p.vertices.front().data(), static_cast<int>(p.vertices.size()),
                                                      static_cast<int>(sizeof(Eigen::Vector3d)));
      hull->initializePolyhedralFeatures();
      shape = std::move(hull);
      break;
    }
  }
  if (p.kind != CollisionPrimitive::Kind::kSphere) shape->setMargin(kShapeMargin);
  shapes.push_back(std::move(shape));
  return shapes.back().get();
}

/// The segment's primitives in one compound, placed relative to its CoM frame.
btCollisionShape* make_segment_shape(const Segment& s, std::vector<std::unique_ptr<btCollisionShape>>& shapes) {
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false, static_cast<int>(s.shapes.size()));
  for (const CollisionPrimitive& p : s.shapes) {
    compound->addChildShape(to_bt(s.X_segment_com.inverse() * p.X_owner_shape), make_primitive(p, shapes));
  }
  shapes.push_back(std::move(compound));
  return shapes.back().get();
}

std::unique_ptr<btMultiBody> make_multibody(const RobotDescription& robot, const SimConfig& config) {
  const Segment& base = robot.segments.front();
  const int num_links = static_cast<int>(robot.segments.size()) - 1;
  auto body = std::make_unique<btMultiBody>(num_links, base.mass, to_bt(base.principal_inertia), config.fixed_base,
                                            /*canSleep=*/false);
  for (int link = 0; link < num_links; ++link) {
    const Segment& s = robot.segments[link + 1];
    const Segment& parent = robot.segments[s.parent];
    // Bullet's link frames are the principal CoM frames (docs/bullet.md, pitfall 8).
    const Eigen::Isometry3d X_pcom_joint = parent.X_segment_com.inverse() * s.X_parent_joint;
    const Eigen::Isometry3d X_pcom_com = X_pcom_joint * s.X_segment_com;
    const Eigen::Matrix3d R_com_S = s.X_segment_com.linear().transpose();
    const Eigen::Quaterniond rot_parent_to_this(Eigen::Matrix3d(X_pcom_com.linear().transpose()));
    body->setupRevolute(link, s.mass, to_bt(s.principal_inertia), s.parent - 1, to_bt(rot_parent_to_this.normalized()),
                        to_bt(Eigen::Vector3d(R_com_S * s.axis)), to_bt(Eigen::Vector3d(X_pcom_joint.translation())),
                        to_bt(Eigen::Vector3d(R_com_S * s.X_segment_com.translation())),
                        /*disableParentCollision=*/true);
  }
  body->finalizeMultiDof();
  body->setLinearDamping(0.0);
  body->setAngularDamping(0.0);
  body->setHasSelfCollision(config.foot_foot_collision);
  return body;
}

}  // namespace

BulletWorld::BulletWorld() = default;
BulletWorld::~BulletWorld() = default;

std::unique_ptr<BulletWorld> build_world(const RobotDescription& robot, const SimConfig& config, const World& world,
                                         const std::vector<int>& foot_of_segment) {
  auto w = std::make_unique<BulletWorld>();
  w->collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  w->dispatcher = std::make_unique<btCollisionDispatcher>(w->collision_config.get());
  w->broadphase = std::make_unique<btDbvtBroadphase>();
  if (config.solver == ContactSolver::kMlcpDantzig && !world.compliance) {
    w->mlcp = std::make_unique<SerializedDantzigSolver>();
    w->solver = std::make_unique<btMultiBodyMLCPConstraintSolver>(w->mlcp.get());
  } else {
    w->solver = std::make_unique<btMultiBodyConstraintSolver>();
  }
  w->world = std::make_unique<btMultiBodyDynamicsWorld>(w->dispatcher.get(), w->broadphase.get(), w->solver.get(),
                                                        w->collision_config.get());
  w->world->setGravity(to_bt(config.gravity_W));
  w->world->getSolverInfo().m_numIterations = config.solver_iterations;
  w->world->getSolverInfo().m_globalCfm = config.global_cfm;
  // Islands stay split: Bullet 3.24 drops every btMultiBodyConstraint when
  // they are not (btMultiBodyInplaceSolverIslandCallback passes the count of
  // the other constraints), and finds a constraint's island through the
  // colliders of its link, so every segment gets a collider (an inert one without shapes).

  add_ground_parts(world, config, kGroundGroup, kLinkGroup | kFootGroup, *w->world, w->shapes, w->ground);

  w->body = make_multibody(robot, config);
  w->world->addMultiBody(w->body.get());

  w->colliders.resize(robot.segments.size());
  for (std::size_t s = 0; s < robot.segments.size(); ++s) {
    const int link = static_cast<int>(s) - 1;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(w->body.get(), link);
    const bool inert = robot.segments[s].shapes.empty();
    const bool foot = foot_of_segment[s] >= 0;
    if (inert) {
      w->shapes.push_back(std::make_unique<btSphereShape>(kInertRadius));
      collider->setCollisionShape(w->shapes.back().get());
    } else {
      collider->setCollisionShape(make_segment_shape(robot.segments[s], w->shapes));
    }
    collider->setFriction(foot ? config.foot_friction : config.link_friction);
    collider->setRestitution(0.0);
    collider->setRollingFriction(0.0);
    collider->setSpinningFriction(0.0);
    collider->setActivationState(DISABLE_DEACTIVATION);
    const int group = inert ? kInertGroup : foot ? kFootGroup : kLinkGroup;
    const int mask = inert ? 0 : kGroundGroup | (foot && config.foot_foot_collision ? kFootGroup : 0);
    w->world->addCollisionObject(collider.get(), group, mask);
    if (link < 0) {
      w->body->setBaseCollider(collider.get());
    } else {
      w->body->getLink(link).m_collider = collider.get();
    }
    w->colliders[s] = std::move(collider);
  }

  for (std::size_t s = 1; s < robot.segments.size(); ++s) {
    const Segment& segment = robot.segments[s];
    if (!segment.limited) continue;
    auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(w->body.get(), static_cast<int>(s) - 1,
                                                                   segment.lower, segment.upper);
    w->world->addMultiBodyConstraint(limit.get());
    w->limits.push_back(std::move(limit));
  }
  return w;
}

}  // namespace dcmstress::sim
