#pragma once
/// @file
/// What a whole-body episode builds before its first step, built without
/// simulating, for `dcmstress robot check`.

#include <string>

#include <Eigen/Core>

#include "dcmstress/sim/sim_config.hpp"

namespace urdf {
class ModelInterface;
}

namespace dcmstress::sim {

/// On each whole-body engine, builds and drops a Simulator for `config` (the
/// URDF as rigid segments with its collision meshes, the feet, Bullet's world
/// or MuJoCo's compiled model) and resets it to q0 (7 + n); steps nothing.
/// @throws dcmstress::InputError "`where`: ENGINE: reason" for anything an
///         engine rejects, MuJoCo's compiler errors included (which an episode
///         reports as internal errors).
void check_simulation(const urdf::ModelInterface& urdf, const SimConfig& config, const Eigen::VectorXd& q0,
                      const std::string& where);

}  // namespace dcmstress::sim
