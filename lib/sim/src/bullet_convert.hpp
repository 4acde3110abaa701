#pragma once
// Eigen <-> Bullet value conversions (double precision build of Bullet).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

namespace dcmstress::sim {

inline btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

inline Eigen::Vector3d to_eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btQuaternion to_bt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }

inline Eigen::Quaterniond to_eigen(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }

inline btTransform to_bt(const Eigen::Isometry3d& X) {
  return btTransform(to_bt(Eigen::Quaterniond(X.linear())), to_bt(Eigen::Vector3d(X.translation())));
}

inline Eigen::Isometry3d to_eigen(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = to_eigen(X.getRotation()).normalized().toRotationMatrix();
  out.translation() = to_eigen(X.getOrigin());
  return out;
}

}  // namespace dcmstress::sim
