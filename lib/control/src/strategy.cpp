#include "dcmstress/control/strategy.hpp"

#include <array>
#include <utility>

namespace dcmstress::control {
namespace {

constexpr std::array<std::pair<Stepping, std::string_view>, 3> kNames{{
    {Stepping::Off, "ankle"},
    {Stepping::SingleAndDouble, "ankle+stepping"},
    {Stepping::SingleSupportOnly, "ankle+stepping-ss"},
}};

constexpr std::string_view kNoStumble = "/no-stumble";

}  // namespace

std::string_view stepping_name(Stepping stepping) noexcept {
  for (const auto& [s, name] : kNames)
    if (s == stepping) return name;
  return "ankle";
}

std::optional<Stepping> stepping_from_name(std::string_view name) noexcept {
  for (const auto& [s, n] : kNames)
    if (n == name) return s;
  return std::nullopt;
}

std::string strategy_name(const Strategy& strategy) {
  std::string name(stepping_name(strategy.stepping));
  if (!strategy.stumble_recovery) name += kNoStumble;
  return name;
}

std::optional<Strategy> strategy_from_name(std::string_view name) noexcept {
  Strategy strategy;
  if (name.ends_with(kNoStumble)) {
    strategy.stumble_recovery = false;
    name.remove_suffix(kNoStumble.size());
  }
  const std::optional<Stepping> stepping = stepping_from_name(name);
  if (!stepping) return std::nullopt;
  strategy.stepping = *stepping;
  return strategy;
}

}  // namespace dcmstress::control
