#include "dcmstress/episode/standing_trial.hpp"

#include <sstream>

#include "dcmstress/episode/run_episode.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::episode {

std::string standing_trial(const robot::RobotAssets& robot) {
  EpisodeSpec spec;
  spec.robot = robot.config.folder;
  spec.termination.max_time = kStandingTrialTime;  // judged before the walk starts (stand_time 1.5 s)
  const EpisodeResult result = run_episode(robot, spec);
  std::ostringstream out;
  out << robot.config.folder.string() << ": ";
  if (result.outcome != Outcome::Recovered) {
    out << "the robot does not stand for " << kStandingTrialTime << " s in the simulator: " << to_string(result.outcome)
        << " (" << result.reason << ")";
    throw InputError(out.str());
  }
  out << "stood " << kStandingTrialTime << " s in Bullet (max DCM error " << result.max_dcm_error << " m)\n";
  return out.str();
}

}  // namespace dcmstress::episode
