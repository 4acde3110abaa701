#include "bullet_contacts.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "bullet_convert.hpp"
#include "bullet_ground.hpp"

namespace dcmstress::sim {

int accumulate_bullet_contacts(const btCollisionDispatcher& dispatcher, const std::vector<int>& foot_of_segment,
                               ContactSensor& sensor) {
  int touching = -1;
  const int num_manifolds = dispatcher.getNumManifolds();
  for (int m = 0; m < num_manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    // A part of the static world has a user index of kGroundPart or kObstaclePart, a robot collider -1.
    const bool ground_is_b = manifold->getBody1()->getUserIndex() > 0;
    const int part = (ground_is_b ? manifold->getBody1() : manifold->getBody0())->getUserIndex();
    if (part <= 0) continue;
    const auto* collider = btMultiBodyLinkCollider::upcast(ground_is_b ? manifold->getBody0() : manifold->getBody1());
    if (collider == nullptr) continue;
    const int segment = collider->m_link + 1;
    const int foot = foot_of_segment[segment];
    // Bullet's normal points from B to A; impulses act on A along it.
    const double sign = ground_is_b ? 1.0 : -1.0;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& pt = manifold->getContactPoint(c);
      if (foot < 0) {
        if (pt.getDistance() <= 0.0 && part == kGroundPart) touching = segment;
        continue;
      }
      const double normal = pt.getAppliedImpulse();
      const Eigen::Vector3d impulse = sign * (normal * to_eigen(pt.m_normalWorldOnB) +
                                              pt.m_appliedImpulseLateral1 * to_eigen(pt.m_lateralFrictionDir1) +
                                              pt.m_appliedImpulseLateral2 * to_eigen(pt.m_lateralFrictionDir2));
      const Eigen::Vector3d p_W = to_eigen(ground_is_b ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      sensor.add(foot, p_W, impulse, normal);
    }
  }
  return touching;
}

}  // namespace dcmstress::sim
