#pragma once
/// @file
/// Gravity, the joint-space mass matrix (CRBA), inverse dynamics (RNEA),
/// frame accelerations and the centroidal momentum.
/// Nothing here allocates.

#include <Eigen/Core>

#include "dcmstress/model/data.hpp"
#include "dcmstress/model/model.hpp"

namespace dcmstress::model {

/// m/s^2, gravity acts along -z of W.
inline constexpr double kGravity = 9.81;

/// J, potential energy m g z_com, after center_of_mass.
double potential_energy(const Model& model, const Data& data);

/// data.g = dU/dq in the layout of v (the generalized forces that hold the
/// robot against gravity: M vdot + h = tau with h = g at rest), after
/// center_of_mass. Base: [0, 0, m g] and (p_com - p_base) x [0, 0, m g];
/// joint j: a_j . ((c_j - o_j) x [0, 0, m_j g]) over the subtree it moves.
void generalized_gravity(const Model& model, Data& data);

/// data.M, the (6 + n) x (6 + n) mass matrix with kinetic energy v' M v / 2,
/// after forward_kinematics. Composite rigid body algorithm (Featherstone,
/// Rigid Body Dynamics Algorithms, 2008, sec. 6.2) with every spatial
/// quantity expressed in W about the W origin, where composite inertias are
/// plain sums: M_ij = S_i' I^c_max(i,j) S_j.
void mass_matrix(const Model& model, Data& data);

/// data.tau = M(q) vdot + C(q, v) v + g(q), the generalized forces that
/// produce the acceleration vdot (layout of v; the base part of vdot is
/// [d/dt v_W_base; d/dt w_W_base]), after forward_kinematics with v.
/// Recursive Newton-Euler algorithm (Featherstone 2008, sec. 5.3) with
/// spatial vectors in W about the W origin; gravity enters as an upward
/// acceleration of the base. Also fills data.A_W_body for frame_acceleration.
void inverse_dynamics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& vdot);

/// data.h = C(q, v) v + g(q) (inverse_dynamics at vdot = 0), after
/// forward_kinematics with v; frame_acceleration then gives Jdot v.
void nonlinear_effects(const Model& model, Data& data);

/// [classical acceleration of the frame origin in W; angular acceleration in W]
/// = J vdot + Jdot v for the vdot of the last inverse_dynamics (vdot = 0 after
/// nonlinear_effects: the drift Jdot v a task-space controller needs).
Vector6d frame_acceleration(const Model& model, const Data& data, FrameId frame);

/// [linear momentum (kg m/s); angular momentum about the CoM (kg m^2/s)], in W,
/// after forward_kinematics with v and center_of_mass.
Vector6d centroidal_momentum(const Model& model, const Data& data);

}  // namespace dcmstress::model
