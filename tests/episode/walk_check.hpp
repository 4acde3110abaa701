#pragma once
/// @file
/// Shared by the walking tests: a gait spec, and the checks every walk must pass.

#include <algorithm>
#include <sstream>
#include <string>

#include "dcmstress/episode/episode_result.hpp"
#include "dcmstress/episode/run_episode.hpp"
#include "episode_fixture.hpp"

namespace dcmstress::test {

inline episode::EpisodeSpec walk(int steps, double length, double t_ss, double t_ds) {
  episode::EpisodeSpec spec;
  spec.gait.steps = steps;
  spec.gait.step_length = length;
  spec.t_ss = t_ss;
  spec.t_ds = t_ds;
  return spec;
}

/// m, the largest touchdown error in xy.
inline double max_touchdown_error(const episode::EpisodeResult& r) {
  double e = 0.0;
  for (const auto& td : r.touchdowns) e = std::max(e, td.error());
  return e;
}

/// rad, the largest touchdown yaw error.
inline double max_touchdown_yaw_error(const episode::EpisodeResult& r) {
  double e = 0.0;
  for (const auto& td : r.touchdowns) e = std::max(e, td.yaw_error());
  return e;
}

/// Walks the spec and names every way the walk misses its bar: a fall, a
/// step not taken, a touchdown off by 2 cm or 0.05 rad or more, a DCM RMS of
/// 1.5 cm or more. Empty when the walk passes.
inline std::string walk_failures(const episode::EpisodeSpec& spec) {
  const episode::EpisodeResult r = episode::run_episode(toro(), spec);
  std::ostringstream out;
  if (r.outcome != episode::Outcome::Recovered)
    out << "outcome " << episode::to_string(r.outcome) << " (" << r.reason << "); ";
  if (r.steps_completed != spec.gait.steps + 1) out << r.steps_completed << " steps; ";
  if (max_touchdown_error(r) >= 0.02) out << "touchdown error " << max_touchdown_error(r) << " m; ";
  if (max_touchdown_yaw_error(r) >= 0.05) out << "touchdown yaw error " << max_touchdown_yaw_error(r) << " rad; ";
  if (r.rms_dcm_error >= 0.015) out << "DCM RMS " << r.rms_dcm_error << " m; ";
  return out.str();
}

}  // namespace dcmstress::test
