#pragma once
/// @file
/// Shared by the walking tests: a gait spec, and the checks every walk must pass.

#include <catch2/catch.hpp>

#include <algorithm>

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

/// Walks the spec: no fall, every step taken, every touchdown within 2 cm
/// and 0.05 rad, DCM RMS under 1.5 cm.
inline void check_walk(const episode::EpisodeSpec& spec) {
  const episode::EpisodeResult r = episode::run_episode(toro(), spec);
  INFO("reason " << r.reason << ", rms " << r.rms_dcm_error << ", max touchdown error " << max_touchdown_error(r)
                 << " m, " << max_touchdown_yaw_error(r) << " rad");
  REQUIRE(r.outcome == episode::Outcome::Recovered);
  CHECK(r.steps_completed == spec.gait.steps + 1);
  CHECK(max_touchdown_error(r) < 0.02);
  CHECK(max_touchdown_yaw_error(r) < 0.05);
  CHECK(r.rms_dcm_error < 0.015);
}

}  // namespace dcmstress::test
