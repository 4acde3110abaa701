#pragma once
/// @file
/// Which whole-body controller turns the walking controller's tasks into
/// torques (docs/controller.md, "The whole-body controllers").

#include <cstdint>
#include <optional>
#include <string_view>

namespace dcmstress::control {

enum class WholeBodyKind : std::uint8_t {
  InverseDynamics,  ///< `inverse-dynamics`: the base rows fix the base acceleration, a heuristic
                    ///< wrench distribution, torques clamped after the fact
  Qp,               ///< `qp`: one QP over base acceleration and contact wrenches with contact
                    ///< wrench cones and torque limits (qp_whole_body_controller.hpp)
};

/// `inverse-dynamics` or `qp`.
std::string_view to_string(WholeBodyKind kind) noexcept;

/// The kind of a name accepted by to_string(), if any.
std::optional<WholeBodyKind> whole_body_kind_from_name(std::string_view name) noexcept;

}  // namespace dcmstress::control
