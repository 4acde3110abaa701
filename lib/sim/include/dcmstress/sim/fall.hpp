#pragma once
/// @file
/// Why an episode was declared fallen.

#include <string>
#include <string_view>

namespace dcmstress::sim {

enum class FallReason {
  kNonFootContact,     ///< a link other than a foot touches the ground
  kPelvisLow,          ///< the pelvis origin is below FallConfig::pelvis_min_height
  kComOutsideSupport,  ///< the CoM is too far from the support polygon of the feet in contact
};

std::string_view to_string(FallReason reason);

/// The first fall of an episode.
struct Fall {
  FallReason reason = FallReason::kPelvisLow;
  double t = 0.0;    // s; simulation time at the end of the step that detected it
  std::string link;  // the link that touched the ground (kNonFootContact only)
};

}  // namespace dcmstress::sim
