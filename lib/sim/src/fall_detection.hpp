#pragma once
// The fall rules of FallConfig, evaluated after a step.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dcmstress/sim/fall.hpp"
#include "dcmstress/sim/sim_config.hpp"

namespace dcmstress::sim {

struct FallCheckInput {
  double t = 0.0;                                        // s
  std::string touching_link;                             // a non-foot link touching the ground; empty if none
  double pelvis_height = 0.0;                            // m; z of the base link origin
  Eigen::Vector2d p_W_com_xy = Eigen::Vector2d::Zero();  // m
  std::vector<Eigen::Vector2d> support_points;           // m; footprint corners of the feet in contact
};

/// The first rule that fires, in the order of FallReason; none while airborne
/// for the support rule (no foot in contact).
std::optional<Fall> check_fall(const FallConfig& config, const FallCheckInput& in);

}  // namespace dcmstress::sim
