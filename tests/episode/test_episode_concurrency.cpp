// Episodes on concurrent threads give the numbers they give alone (ctest
// label `sim`). Two episodes of campaigns/default.toml: 394 (`ankle`, a
// fall during which Bullet's Dantzig LCP fails 76 times) next to 401
// (`ankle+stepping`, no LCP failure alone). Bullet 3.24 keeps the Dantzig
// solver's failure flag in one global (docs/bullet.md, pitfall 15): without
// lib/sim's serialized solves, 401 run beside 394 read 394's failures and
// came out different in 2 to 13 of 15 rounds.

#include <catch2/catch.hpp>

#include <array>
#include <thread>

#include "dcmstress/episode/run_episode.hpp"
#include "episode_fixture.hpp"

using namespace dcmstress;

namespace {

episode::EpisodeSpec default_campaign_episode(control::Stepping stepping, double offset, double impulse) {
  episode::EpisodeSpec spec;
  spec.gait.steps = 6;
  spec.gait.step_length = 0.15;
  spec.strategy.stepping = stepping;
  episode::Push push;
  push.force.at = {3, dcm::Support::Single, offset};
  push.force.direction_deg = 180.0;
  push.force.impulse = impulse;
  push.force.duration = 0.1;
  spec.push = push;
  return spec;
}

/// The metrics of a result, to compare bit for bit.
std::array<double, 4> metrics(const episode::EpisodeResult& r) {
  return {r.end_time, r.max_dcm_error, r.rms_dcm_error, r.max_step_adjustment};
}

}  // namespace

TEST_CASE("an episode beside a failing-LCP episode gives the numbers it gives alone", "[episode][sim]") {
  const episode::EpisodeSpec failing = default_campaign_episode(control::Stepping::Off, 0.015587341200915173, 24.0);
  const episode::EpisodeSpec healthy =
      default_campaign_episode(control::Stepping::SingleAndDouble, 0.06336771188829647, 28.0);
  const auto alone_failing = metrics(episode::run_episode(test::toro(), failing));
  const auto alone_healthy = metrics(episode::run_episode(test::toro(), healthy));
  for (int round = 0; round < 10; ++round) {
    episode::EpisodeResult beside_failing, beside_healthy;
    {
      const std::jthread other([&] { beside_failing = episode::run_episode(test::toro(), failing); });
      beside_healthy = episode::run_episode(test::toro(), healthy);
    }
    INFO("round " << round);
    CHECK(metrics(beside_healthy) == alone_healthy);
    CHECK(metrics(beside_failing) == alone_failing);
  }
}
