#include "dcmstress/sim/fall.hpp"

namespace dcmstress::sim {

std::string_view to_string(FallReason reason) {
  switch (reason) {
    case FallReason::kNonFootContact: return "non_foot_contact";
    case FallReason::kPelvisLow: return "pelvis_low";
    case FallReason::kComOutsideSupport: return "com_outside_support";
  }
  return "unknown";
}

}  // namespace dcmstress::sim
