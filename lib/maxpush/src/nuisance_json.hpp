#pragma once
/// @file
/// The nuisance distributions of a curve search as JSON, for campaign.json and curve_summary.json.

#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "dcmstress/maxpush/curve_nuisance.hpp"

namespace dcmstress::maxpush {

/// [{"name", "distribution": "uniform", "min", "max"} or {"name", "distribution": "normal", "mean", "sd", "min",
/// "max"}], in column order.
inline nlohmann::json nuisances_json(const std::vector<Nuisance>& nuisances) {
  nlohmann::json list = nlohmann::json::array();
  for (const Nuisance& n : nuisances) {
    if (const auto* u = std::get_if<campaign::Uniform>(&n.source)) {
      list.push_back({{"name", n.name}, {"distribution", "uniform"}, {"min", u->min}, {"max", u->max}});
    } else {
      const campaign::Normal& d = std::get<campaign::Normal>(n.source);
      list.push_back({{"name", n.name},
                      {"distribution", "normal"},
                      {"mean", d.mean},
                      {"sd", d.sd},
                      {"min", d.min},
                      {"max", d.max}});
    }
  }
  return list;
}

}  // namespace dcmstress::maxpush
