#include "dcmstress/campaign/shared_prefix.hpp"

#include <algorithm>
#include <exception>
#include <string_view>

#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/episode/episode_run.hpp"
#include "dcmstress/executor/fork_server.hpp"

namespace dcmstress::campaign {
namespace {

/// Whether a parameter sets a perturbation (a branch) rather than the walk (the prefix).
bool perturbs(const Parameter& p) { return p.target != ParameterTarget::Gait; }

}  // namespace

PrefixPlace prefix_place(const CampaignSpec& spec, const robot::RobotAssets& robot, std::size_t index) {
  const std::size_t strategy = index % spec.strategies.size();
  const std::vector<double> values = case_values(spec, index / spec.strategies.size());
  PrefixPlace place;
  place.key.strategy = strategy;
  for (std::size_t k = 0; k < spec.parameters.size(); ++k)
    if (!perturbs(spec.parameters[k])) place.key.values.push_back(values[k]);
  try {
    place.steps = episode::shared_steps(robot, episode_spec(spec, strategy, values));
  } catch (const std::exception&) {
    place.alone = true;
  }
  return place;
}

std::vector<std::size_t> order_by_prefix(const CampaignSpec& spec, const robot::RobotAssets& robot,
                                         std::vector<std::size_t> indices) {
  std::vector<std::pair<PrefixPlace, std::size_t>> placed;
  placed.reserve(indices.size());
  for (const std::size_t index : indices) placed.emplace_back(prefix_place(spec, robot, index), index);
  std::sort(placed.begin(), placed.end(), [](const auto& a, const auto& b) {
    if (a.first.key != b.first.key) return a.first.key < b.first.key;
    if (a.first.steps != b.first.steps) return a.first.steps < b.first.steps;
    return a.second < b.second;
  });
  for (std::size_t k = 0; k < placed.size(); ++k) indices[k] = placed[k].second;
  return indices;
}

SharedPrefixRunner::SharedPrefixRunner(const robot::RobotAssets& robot, const CampaignSpec& spec,
                                       std::optional<std::size_t> inject_failure)
    : robot_(robot),
      spec_(spec),
      inject_failure_(inject_failure),
      trunk_(robot, [&spec, inject_failure](std::string_view request, const EpisodeRunner& run) {
        const std::size_t index = std::stoul(std::string(request));
        return episodes_csv_row(spec, campaign_record(spec, index, inject_failure, run));
      }) {}

std::string SharedPrefixRunner::run(std::size_t index) {
  const PrefixPlace place = prefix_place(spec_, robot_, index);
  if (place.alone) {
    return executor::run_in_fork(
        [&] { return episodes_csv_row(spec_, run_campaign_episode(robot_, spec_, index, inject_failure_)); });
  }
  const std::size_t strategy = index % spec_.strategies.size();
  const episode::EpisodeSpec member =
      episode_spec(spec_, strategy, case_values(spec_, index / spec_.strategies.size()));
  return trunk_.call(episode::prefix_of(member), place.steps, std::to_string(index));
}

}  // namespace dcmstress::campaign
