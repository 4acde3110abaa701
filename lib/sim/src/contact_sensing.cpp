#include "contact_sensing.hpp"

#include <utility>

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "bullet_convert.hpp"

namespace dcmstress::sim {

ContactSensor::ContactSensor(std::vector<int> foot_of_segment, int num_feet)
    : foot_of_segment_(std::move(foot_of_segment)), sums_(num_feet) {}

void ContactSensor::begin_step() {
  for (Sums& s : sums_) s = Sums{};
}

int ContactSensor::accumulate(const btCollisionDispatcher& dispatcher, const btCollisionObject& ground) {
  int touching = -1;
  for (Sums& s : sums_) s.points_last_substep = 0;
  const int num_manifolds = dispatcher.getNumManifolds();
  for (int m = 0; m < num_manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool ground_is_b = manifold->getBody1() == &ground;
    if (!ground_is_b && manifold->getBody0() != &ground) continue;
    const auto* collider = btMultiBodyLinkCollider::upcast(ground_is_b ? manifold->getBody0() : manifold->getBody1());
    if (collider == nullptr) continue;
    const int segment = collider->m_link + 1;
    const int foot = foot_of_segment_[segment];
    // Bullet's normal points from B to A; impulses act on A along it.
    const double sign = ground_is_b ? 1.0 : -1.0;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& pt = manifold->getContactPoint(c);
      if (foot < 0) {
        if (pt.getDistance() <= 0.0) touching = segment;
        continue;
      }
      const double normal = pt.getAppliedImpulse();
      const Eigen::Vector3d impulse = sign * (normal * to_eigen(pt.m_normalWorldOnB) +
                                              pt.m_appliedImpulseLateral1 * to_eigen(pt.m_lateralFrictionDir1) +
                                              pt.m_appliedImpulseLateral2 * to_eigen(pt.m_lateralFrictionDir2));
      const Eigen::Vector3d p_W = to_eigen(ground_is_b ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      Sums& s = sums_[foot];
      s.impulse_W += impulse;
      s.moment_W_o += p_W.cross(impulse);
      s.normal_impulse += normal;
      s.normal_weighted_point += normal * p_W;
      if (normal > 0.0) ++s.points_last_substep;
    }
  }
  return touching;
}

void ContactSensor::finish(double dt, const std::vector<Eigen::Vector3d>& p_W_foot,
                           std::vector<FootContact>& feet) const {
  feet.resize(sums_.size());
  for (std::size_t f = 0; f < sums_.size(); ++f) {
    const Sums& s = sums_[f];
    FootContact& out = feet[f];
    out.in_contact = s.normal_impulse > 0.0;
    out.num_points = s.points_last_substep;
    out.f_W = s.impulse_W / dt;
    out.tau_W_foot = (s.moment_W_o - p_W_foot[f].cross(s.impulse_W)) / dt;
    out.p_W_cop =
        out.in_contact ? Eigen::Vector3d(s.normal_weighted_point / s.normal_impulse) : Eigen::Vector3d::Zero();
  }
}

}  // namespace dcmstress::sim
