#pragma once
/// @file
/// Bullet's side of contact sensing: the contact manifolds of the substep just
/// solved, read into the engine-neutral ContactSensor.

#include <vector>

#include "contact_sensing.hpp"

class btCollisionDispatcher;

namespace dcmstress::sim {

/// Adds the contact impulses of every part of the static world on the feet
/// to `sensor` (after ContactSensor::begin_substep) and returns the segment of
/// a non-foot link touching a ground part (not an obstacle,
/// bullet_ground.hpp), -1 if there is none. `foot_of_segment[s]`: the foot
/// segment s belongs to, -1 for none.
int accumulate_bullet_contacts(const btCollisionDispatcher& dispatcher, const std::vector<int>& foot_of_segment,
                               ContactSensor& sensor);

}  // namespace dcmstress::sim
