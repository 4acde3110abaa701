#include <cassert>

#include "dcmstress/model/dynamics.hpp"

namespace dcmstress::model {
namespace {

// Spatial vectors in W about the W origin, linear part first: motion
// V = [v_O; w] (v_O: velocity of the body point at the W origin), force
// F = [f; n_O] (n_O: moment about the W origin).

// V x M for motion vectors.
Vector6d cross_motion(const Vector6d& V, const Vector6d& M) {
  Vector6d out;
  out.head<3>() = V.tail<3>().cross(M.head<3>()) + V.head<3>().cross(M.tail<3>());
  out.tail<3>() = V.tail<3>().cross(M.tail<3>());
  return out;
}

// V x* F for force vectors.
Vector6d cross_force(const Vector6d& V, const Vector6d& F) {
  Vector6d out;
  out.head<3>() = V.tail<3>().cross(F.head<3>());
  out.tail<3>() = V.tail<3>().cross(F.tail<3>()) + V.head<3>().cross(F.head<3>());
  return out;
}

// I X: the momentum [m (x_O + w x c); I_c w + c x m (x_O + w x c)] of a body
// with spatial motion X = [x_O; w], without forming the 6 x 6 inertia.
Vector6d inertia_times(const Inertia& inertia, const Eigen::Isometry3d& X_W_body, const Vector6d& X) {
  const Eigen::Vector3d c = X_W_body * inertia.p_B_com;
  const Eigen::Matrix3d& R = X_W_body.linear();
  const Eigen::Vector3d w = X.tail<3>();
  Vector6d out;
  out.head<3>() = inertia.mass * (X.head<3>() + w.cross(c));
  out.tail<3>() = R * (inertia.I_com_B * (R.transpose() * w)) + c.cross(out.head<3>());
  return out;
}

Vector6d spatial_velocity(const Data& data, BodyId i) {
  Vector6d V;
  V.head<3>() = data.v_W_body[i] - data.w_W_body[i].cross(data.X_W_body[i].translation());
  V.tail<3>() = data.w_W_body[i];
  return V;
}

// RNEA; `vdot` may be null for vdot = 0. Writes A_W_body, F_W_body, returns tau in `out`.
void rnea(const Model& model, Data& data, const double* vdot, Eigen::Ref<Eigen::VectorXd> out) {
  const auto& bodies = model.bodies();
  const auto vdot_at = [vdot](Eigen::Index k) { return vdot ? vdot[k] : 0.0; };

  // Base: v_O = v_base + p0 x w, so a_O = vdot_base + v_base x w + p0 x wdot.
  const Eigen::Vector3d p0 = data.X_W_body[0].translation();
  const Eigen::Vector3d wdot(vdot_at(3), vdot_at(4), vdot_at(5));
  data.A_W_body[0].head<3>() =
      Eigen::Vector3d(vdot_at(0), vdot_at(1), vdot_at(2)) + data.v_W_body[0].cross(data.w_W_body[0]) + p0.cross(wdot);
  data.A_W_body[0].tail<3>() = wdot;
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(5 + i);
    Vector6d S;
    S.head<3>() = data.X_W_body[i].translation().cross(data.axis_W[i]);
    S.tail<3>() = data.axis_W[i];
    // A_i = A_p + S qddot + V_i x (S qdot), with S qdot = V_i - V_p (S is fixed in body i)
    const Vector6d V_i = spatial_velocity(data, i);
    const Vector6d S_qdot = V_i - spatial_velocity(data, bodies[i].parent);
    data.A_W_body[i] = data.A_W_body[bodies[i].parent] + S * vdot_at(k) + cross_motion(V_i, S_qdot);
  }
  // Gravity as an upward acceleration of every body: A_g = [0, 0, g; 0].
  Vector6d A_gravity = Vector6d::Zero();
  A_gravity[2] = kGravity;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Vector6d V = spatial_velocity(data, i);
    data.F_W_body[i] = inertia_times(bodies[i].inertia, data.X_W_body[i], data.A_W_body[i] + A_gravity) +
                       cross_force(V, inertia_times(bodies[i].inertia, data.X_W_body[i], V));
  }
  for (std::size_t i = bodies.size() - 1; i > 0; --i) {
    data.F_W_body[bodies[i].parent] += data.F_W_body[i];
    const auto k = static_cast<Eigen::Index>(5 + i);
    out[k] = data.X_W_body[i].translation().cross(data.axis_W[i]).dot(data.F_W_body[i].head<3>()) +
             data.axis_W[i].dot(data.F_W_body[i].tail<3>());
  }
  // Base: S_base' F = [f; n_O - p0 x f] (the torque about the pelvis origin).
  out.head<3>() = data.F_W_body[0].head<3>();
  out.segment<3>(3) = data.F_W_body[0].tail<3>() - p0.cross(data.F_W_body[0].head<3>());
}

}  // namespace

void inverse_dynamics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& vdot) {
  assert(vdot.size() == model.nv());
  rnea(model, data, vdot.data(), data.tau);
}

void nonlinear_effects(const Model& model, Data& data) { rnea(model, data, nullptr, data.h); }

Vector6d frame_acceleration(const Model& model, const Data& data, FrameId frame) {
  const Frame& f = model.frames()[frame];
  const Eigen::Vector3d p = data.X_W_body[f.body] * f.X_body_frame.translation();
  const Eigen::Vector3d& w = data.w_W_body[f.body];
  const Vector6d& A = data.A_W_body[f.body];
  const Eigen::Vector3d p_dot = data.v_W_body[f.body] + w.cross(p - data.X_W_body[f.body].translation());
  // p'' = a_O + wdot x p + w x p'
  Vector6d a;
  a.head<3>() = A.head<3>() + A.tail<3>().cross(p) + w.cross(p_dot);
  a.tail<3>() = A.tail<3>();
  return a;
}

}  // namespace dcmstress::model
