#include "fall_detection.hpp"

#include "support_polygon.hpp"

namespace dcmstress::sim {

std::optional<Fall> check_fall(const FallConfig& config, const FallCheckInput& in) {
  if (!in.touching_link.empty()) return Fall{FallReason::kNonFootContact, in.t, in.touching_link};
  if (in.pelvis_height < config.pelvis_min_height) return Fall{FallReason::kPelvisLow, in.t, {}};
  if (!in.support_points.empty() &&
      distance_outside(convex_hull(in.support_points), in.p_W_com_xy) > config.com_max_distance_to_support) {
    return Fall{FallReason::kComOutsideSupport, in.t, {}};
  }
  return std::nullopt;
}

}  // namespace dcmstress::sim
