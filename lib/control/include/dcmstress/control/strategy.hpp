#pragma once
/// @file
/// Balance strategies as configuration of the one controller pipeline.

#include <optional>
#include <string>
#include <string_view>

namespace dcmstress::control {

/// When the stepping strategy (seed paper section IV) may move footsteps.
enum class Stepping {
  Off,                ///< `ankle`: the CoP within the real foot is all there is
  SingleAndDouble,    ///< `ankle+stepping`: the paper, active in SS and DS
  SingleSupportOnly,  ///< `ankle+stepping-ss`: as in earlier work, SS only
};

struct Strategy {
  Stepping stepping = Stepping::SingleAndDouble;
  bool stumble_recovery = true;  ///< seed paper section V: the VRP follows the swing-foot error
  bool operator==(const Strategy&) const = default;
};

/// `ankle`, `ankle+stepping` or `ankle+stepping-ss`.
std::string_view stepping_name(Stepping stepping) noexcept;

/// The stepping mode of a name accepted by stepping_name(), if any.
std::optional<Stepping> stepping_from_name(std::string_view name) noexcept;

/// The strategy's name: the stepping name, with "/no-stumble" appended when
/// stumble recovery is off (e.g. "ankle+stepping/no-stumble").
std::string strategy_name(const Strategy& strategy);

/// The strategy of a name produced by strategy_name(), if any.
std::optional<Strategy> strategy_from_name(std::string_view name) noexcept;

}  // namespace dcmstress::control
