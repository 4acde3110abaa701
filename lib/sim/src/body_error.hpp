#pragma once
/// @file
/// The simulated robot's body error (dcmstress/sim/world.hpp's BodyError)
/// applied to its RobotDescription, which both engines, the CoM and the fall
/// rules read.

#include "dcmstress/sim/world.hpp"
#include "robot_description.hpp"

namespace dcmstress::sim {

/// `robot` with every segment's mass and principal inertia times error.mass_scale (frames
/// unchanged), then error.payload_mass added as a point mass at error.p_link_payload of
/// error.payload_link to that link's segment: the segment's centre of mass moves to the
/// mass-weighted mean c' = (m c + m_p p) / (m + m_p) and its inertia about c' is
/// I_c + m (|c - c'|^2 1 - (c - c')(c - c')^T) + m_p (|p - c'|^2 1 - (p - c')(p - c')^T)
/// (parallel axes), re-diagonalised. A default error returns `robot` unchanged.
/// @throws dcmstress::InputError for an unknown payload link (with a payload).
RobotDescription apply_body_error(RobotDescription robot, const BodyError& error);

}  // namespace dcmstress::sim
