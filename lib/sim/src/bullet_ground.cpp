#include "bullet_ground.hpp"

#include <algorithm>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include "bullet_convert.hpp"

namespace dcmstress::sim {
namespace {

constexpr double kGroundHalfSize = 100.0;     // m; the flat ground is a box with its top face at base_height
constexpr double kGroundHalfThickness = 0.5;  // m
constexpr double kBoxMargin = 0.002;          // m, at most; boxes keep their outer size
constexpr double kMinHeightRange = 1e-6;      // m, of a height field's bounding box

/// One static part with the ground's contact properties.
void add_part(btCollisionShape* shape, const btTransform& X_W_part, int kind, const World& world,
              const SimConfig& config, int group, int mask, btMultiBodyDynamicsWorld& dynamics,
              std::vector<std::unique_ptr<btCollisionObject>>& parts) {
  auto part = std::make_unique<btCollisionObject>();
  part->setCollisionShape(shape);
  part->setWorldTransform(X_W_part);
  part->setFriction(config.ground_friction);
  part->setRestitution(0.0);
  part->setRollingFriction(0.0);
  part->setSpinningFriction(0.0);
  part->setUserIndex(kind);
  if (world.compliance) {
    // Per sole corner (a sole touches at its 4 corners). Bullet combines the two bodies'
    // stiffnesses in series and their dampings in parallel (docs/bullet.md, pitfall 17).
    part->setContactStiffnessAndDamping(world.compliance->stiffness / 4.0,
                                        world.compliance->damping / 4.0 - kBulletColliderDamping);
  }
  dynamics.addCollisionObject(part.get(), group, mask);
  parts.push_back(std::move(part));
}

}  // namespace

void add_ground_parts(const World& world, const SimConfig& config, int group, int mask,
                      btMultiBodyDynamicsWorld& dynamics, std::vector<std::unique_ptr<btCollisionShape>>& shapes,
                      std::vector<std::unique_ptr<btCollisionObject>>& parts) {
  // Boxes with polyhedral features: mesh hulls meet them by polyhedral clipping (docs/bullet.md, "Meshes").
  auto ground = std::make_unique<btBoxShape>(btVector3(kGroundHalfSize, kGroundHalfSize, kGroundHalfThickness));
  ground->initializePolyhedralFeatures();
  shapes.push_back(std::move(ground));
  add_part(shapes.back().get(),
           btTransform(btQuaternion::getIdentity(), btVector3(0.0, 0.0, world.base_height - kGroundHalfThickness)),
           kGroundPart, world, config, group, mask, dynamics, parts);

  for (const WorldBox& box : world.boxes) {
    auto shape = std::make_unique<btBoxShape>(to_bt(box.half_size));
    shape->setMargin(std::min(kBoxMargin, 0.5 * box.half_size.minCoeff()));
    shape->initializePolyhedralFeatures();
    shapes.push_back(std::move(shape));
    add_part(shapes.back().get(), to_bt(box.X_W_box), box.obstacle ? kObstaclePart : kGroundPart, world, config, group,
             mask, dynamics, parts);
  }

  if (world.height_field) {
    const HeightField& h = *world.height_field;
    const auto [lowest, highest] = std::minmax_element(h.heights.begin(), h.heights.end());
    const double low = *lowest;
    const double high = std::max(*highest, low + kMinHeightRange);  // a flat field collides with nothing
    // Cell (i, j) is split along (i, j)-(i + 1, j + 1), MuJoCo's diagonal (docs/bullet.md, "The world").
    auto shape = std::make_unique<btHeightfieldTerrainShape>(h.nx, h.ny, h.heights.data(), low, high, /*upAxis=*/2,
                                                             /*flipQuadEdges=*/true);
    shape->setLocalScaling(btVector3(h.cell, h.cell, 1.0));
    shapes.push_back(std::move(shape));
    // Bullet centres the shape on its bounding box.
    add_part(shapes.back().get(),
             btTransform(btQuaternion::getIdentity(),
                         btVector3(h.p_W_center.x(), h.p_W_center.y(), 0.5 * (low + high))),
             kGroundPart, world, config, group, mask, dynamics, parts);
  }
}

}  // namespace dcmstress::sim
