#pragma once
/// @file
/// The static world of a Bullet world (dcmstress/sim/world.hpp): the flat
/// ground, boxes, a height field, the compliance of every part. Each part is
/// a static btCollisionObject whose user index says what it is.

#include <memory>
#include <vector>

#include "dcmstress/sim/sim_config.hpp"
#include "dcmstress/sim/world.hpp"

class btCollisionObject;
class btCollisionShape;
class btMultiBodyDynamicsWorld;

namespace dcmstress::sim {

/// User indices of the world's parts (robot colliders keep Bullet's -1).
inline constexpr int kGroundPart = 1;    ///< a robot link other than a foot touching it is a fall
inline constexpr int kObstaclePart = 2;  ///< touching it is no fall

/// The robot colliders' own contact damping, Bullet's default (btCollisionObject): N s/m.
inline constexpr double kBulletColliderDamping = 0.1;

/// Adds the parts of `world` to `dynamics` in collision group `group` (meeting `mask`): first the
/// flat ground (a box as today's), then the boxes, then the height field. Their shapes go to
/// `shapes`, the objects to `parts`; the height field reads world.height_field->heights, which
/// must outlive the parts.
void add_ground_parts(const World& world, const SimConfig& config, int group, int mask,
                      btMultiBodyDynamicsWorld& dynamics, std::vector<std::unique_ptr<btCollisionShape>>& shapes,
                      std::vector<std::unique_ptr<btCollisionObject>>& parts);

}  // namespace dcmstress::sim
