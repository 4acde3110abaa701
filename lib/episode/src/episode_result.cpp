#include "dcmstress/episode/episode_result.hpp"

namespace dcmstress::episode {

std::string_view to_string(Outcome outcome) noexcept {
  switch (outcome) {
    case Outcome::Recovered: return "recovered";
    case Outcome::Fell: return "fell";
    case Outcome::Error: return "error";
  }
  return "error";
}

std::optional<Outcome> outcome_from_string(std::string_view text) noexcept {
  for (const Outcome outcome : {Outcome::Recovered, Outcome::Fell, Outcome::Error})
    if (to_string(outcome) == text) return outcome;
  return std::nullopt;
}

}  // namespace dcmstress::episode
