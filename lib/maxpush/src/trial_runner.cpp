#include "dcmstress/maxpush/trial_runner.hpp"

#include <algorithm>
#include <exception>

#include "dcmstress/episode/episode_run.hpp"
#include "dcmstress/episode/run_episode.hpp"
#include "dcmstress/sim/engine_kind.hpp"

namespace dcmstress::maxpush {
namespace {

/// The outcome of the request's episode run by `run`.
TrialOutcome outcome_of(const TrialRunner::EpisodeOf& episode_of, std::string_view request,
                        const campaign::EpisodeRunner& run) {
  try {
    const episode::EpisodeResult result = run(episode_of(request));
    return {result.outcome, result.reason};
  } catch (const std::exception& e) {
    return {episode::Outcome::Error, e.what()};
  }
}

/// "<outcome> <reason>", what a trunk's child answers.
std::string encode(const TrialOutcome& t) { return std::string(episode::to_string(t.outcome)) + " " + t.reason; }

TrialOutcome decode(std::string_view text) {
  const std::size_t space = text.find(' ');
  return {*episode::outcome_from_string(text.substr(0, space)), std::string(text.substr(space + 1))};
}

}  // namespace

long search_shared_steps(const MaxPushSpec& spec, const robot::RobotAssets& robot, std::size_t index) {
  episode::EpisodeSpec episode = search_episode(spec, search_point(spec, index), spec.range.min);
  if (spec.method == SearchMethod::Curve) episode.push->force.at.offset -= spec.curve.offset_jitter;
  return episode::shared_steps(robot, episode);
}

std::vector<std::size_t> searches_by_prefix(const MaxPushSpec& spec, const robot::RobotAssets& robot) {
  struct Placed {
    std::size_t strategy;
    long steps;
    std::size_t index;
    auto operator<=>(const Placed&) const = default;
  };
  std::vector<Placed> placed;
  for (std::size_t index = 0; index < search_count(spec); ++index)
    placed.push_back({search_point(spec, index).strategy, search_shared_steps(spec, robot, index), index});
  std::sort(placed.begin(), placed.end());
  std::vector<std::size_t> order;
  for (const Placed& p : placed) order.push_back(p.index);
  return order;
}

TrialRunner::TrialRunner(const robot::RobotAssets& robot, bool shared, EpisodeOf episode_of)
    : robot_(robot),
      shared_(shared),
      episode_of_(std::move(episode_of)),
      trunk_(robot, [this](std::string_view request, const campaign::EpisodeRunner& run) {
        return encode(outcome_of(episode_of_, request, run));
      }) {}

TrialOutcome TrialRunner::run(const std::string& request, long max_steps) {
  const campaign::EpisodeRunner alone = [this](const episode::EpisodeSpec& e) {
    return episode::run_episode(robot_, e);
  };
  if (!shared_) return outcome_of(episode_of_, request, alone);
  episode::EpisodeSpec episode;
  try {
    episode = episode_of_(request);
  } catch (const std::exception&) {
    return outcome_of(episode_of_, request, alone);  // raises the same error, simulating nothing
  }
  if (!sim::simulates_whole_body(episode.engine)) return outcome_of(episode_of_, request, alone);
  const long steps = std::min(max_steps, episode::shared_steps(robot_, episode));
  return decode(trunk_.call(episode::prefix_of(episode), steps, request));
}

}  // namespace dcmstress::maxpush
