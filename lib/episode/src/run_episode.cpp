#include "dcmstress/episode/run_episode.hpp"

#include "dcmstress/episode/episode_run.hpp"
#include "dcmstress/sim/engine_kind.hpp"
#include "run_reduced_episode.hpp"

namespace dcmstress::episode {

EpisodeResult run_episode(const robot::RobotAssets& robot, const EpisodeSpec& spec, EpisodeObserver* observer) {
  if (!sim::simulates_whole_body(spec.engine)) return run_reduced_episode(robot, spec, observer);
  EpisodeRun run(robot, spec);
  run.branch(spec, observer);
  return run.finish();
}

}  // namespace dcmstress::episode
