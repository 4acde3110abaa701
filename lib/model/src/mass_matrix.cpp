#include "dcmstress/model/dynamics.hpp"

namespace dcmstress::model {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d S;
  S << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return S;
}

// Spatial inertia about the W origin for twists V = [v_O; w] (v_O: velocity
// of the body point at the W origin): T = V' I V / 2 with
// I = [m 1, -m [c]x; m [c]x, I_c - m [c]x [c]x].
Matrix6d spatial_inertia_W(const Inertia& inertia, const Eigen::Isometry3d& X_W_body) {
  const Eigen::Vector3d c = X_W_body * inertia.p_B_com;
  const Eigen::Matrix3d R = X_W_body.linear();
  const Eigen::Matrix3d mC = inertia.mass * skew(c);
  Matrix6d I;
  I.topLeftCorner<3, 3>() = inertia.mass * Eigen::Matrix3d::Identity();
  I.topRightCorner<3, 3>() = -mC;
  I.bottomLeftCorner<3, 3>() = mC;
  I.bottomRightCorner<3, 3>() = R * inertia.I_com_B * R.transpose() - mC * skew(c);
  return I;
}

// S_base' F for the base's six columns: linear [1; 0], angular [[p0]x; 1].
Vector6d base_transpose_times(const Eigen::Vector3d& p0, const Vector6d& F) {
  Vector6d out;
  out.head<3>() = F.head<3>();
  out.tail<3>() = F.tail<3>() - p0.cross(F.head<3>());
  return out;
}

}  // namespace

void mass_matrix(const Model& model, Data& data) {
  const auto& bodies = model.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    data.I_W_composite[i] = spatial_inertia_W(bodies[i].inertia, data.X_W_body[i]);
  }
  for (std::size_t i = bodies.size() - 1; i > 0; --i) {
    data.I_W_composite[bodies[i].parent] += data.I_W_composite[i];
  }
  const Eigen::Vector3d p0 = data.X_W_body[0].translation();
  Matrix6d S_base = Matrix6d::Identity();
  S_base.block<3, 3>(0, 3) = skew(p0);
  data.M.topLeftCorner<6, 6>() = S_base.transpose() * data.I_W_composite[0] * S_base;
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    Vector6d S_i;
    S_i.head<3>() = data.X_W_body[i].translation().cross(data.axis_W[i]);
    S_i.tail<3>() = data.axis_W[i];
    const Vector6d F = data.I_W_composite[i] * S_i;
    const auto ci = static_cast<Eigen::Index>(5 + i);
    data.M(ci, ci) = S_i.dot(F);
    for (BodyId j = bodies[i].parent; j != 0; j = bodies[j].parent) {
      Vector6d S_j;
      S_j.head<3>() = data.X_W_body[j].translation().cross(data.axis_W[j]);
      S_j.tail<3>() = data.axis_W[j];
      const auto cj = static_cast<Eigen::Index>(5 + j);
      data.M(cj, ci) = data.M(ci, cj) = S_j.dot(F);
    }
    const Vector6d base_column = base_transpose_times(p0, F);
    data.M.block<6, 1>(0, ci) = base_column;
    data.M.block<1, 6>(ci, 0) = base_column.transpose();
  }
}

}  // namespace dcmstress::model
