#pragma once
/// @file
/// Test support: random states of a lib/model robot, for checks at many
/// configurations (seeded: every run draws the same states).

#include <random>

#include <Eigen/Core>

#include "dcmstress/model/model.hpp"

namespace dcmstress::test {

/// A random configuration: base anywhere within 1 m of the origin, any
/// orientation, joints uniform within their limits.
Eigen::VectorXd random_configuration(const model::Model& model, std::mt19937& rng);

/// A random generalized velocity with entries in [-1, 1].
Eigen::VectorXd random_velocity(const model::Model& model, std::mt19937& rng);

}  // namespace dcmstress::test
