#pragma once
/// @file
/// A rigid body's principal axes: the rotation and the principal moments of
/// its inertia about its centre of mass.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace dcmstress::sim {

/// I_com = R_S_com diag(principal) R_S_com^T with det R_S_com = +1; a diagonal I_com keeps the
/// identity (and its own diagonal, exactly).
inline void principal_axes(const Eigen::Matrix3d& I_com, Eigen::Matrix3d& R_S_com, Eigen::Vector3d& principal) {
  R_S_com.setIdentity();
  principal = I_com.diagonal();
  if (I_com(0, 1) == 0.0 && I_com(0, 2) == 0.0 && I_com(1, 2) == 0.0) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_com);
  R_S_com = eig.eigenvectors();
  if (R_S_com.determinant() < 0.0) R_S_com.col(2) = -R_S_com.col(2);
  principal = eig.eigenvalues();
}

}  // namespace dcmstress::sim
