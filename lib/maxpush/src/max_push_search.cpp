#include "dcmstress/maxpush/max_push_search.hpp"

namespace dcmstress::maxpush {

std::string_view to_string(Censoring censoring) noexcept {
  switch (censoring) {
    case Censoring::Below: return "below";
    case Censoring::Above: return "above";
    case Censoring::None: break;
  }
  return "none";
}

std::optional<SearchResult> search_max_push(const ImpulseRange& range, const ImpulseTrial& trial) {
  SearchResult result;
  const auto run = [&](double impulse) {
    const std::optional<bool> recovered = trial(impulse);
    if (recovered) ++result.episodes;
    return recovered;
  };
  const std::optional<bool> at_min = run(range.min);
  if (!at_min) return std::nullopt;
  if (!*at_min) {
    result.censoring = Censoring::Below;
    result.min_fell = range.min;
    return result;
  }
  const std::optional<bool> at_max = run(range.max);
  if (!at_max) return std::nullopt;
  if (*at_max) {
    result.censoring = Censoring::Above;
    result.max_recovered = range.max;
    return result;
  }
  double lo = range.min, hi = range.max;
  while (hi - lo > range.tolerance) {
    const double mid = lo + (hi - lo) / 2.0;
    const std::optional<bool> recovered = run(mid);
    if (!recovered) return std::nullopt;
    (*recovered ? lo : hi) = mid;
  }
  result.max_recovered = lo;
  result.min_fell = hi;
  return result;
}

}  // namespace dcmstress::maxpush
