// Max-push searches: their count and index order (strategy, then direction,
// then timing, the last varying fastest), the planned push timings (the
// campaign's first, a sampled instant equal to it not twice, offsets rounded
// to 1 ns) and the episode of a search at an impulse.

#include <catch2/catch.hpp>

#include <cstddef>
#include <string>

#include "dcmstress/maxpush/max_push_spec.hpp"
#include "dcmstress/maxpush/max_push_toml.hpp"

using namespace dcmstress::maxpush;
using dcmstress::control::Stepping;
using dcmstress::dcm::Support;
using dcmstress::episode::EpisodeSpec;

namespace {

const std::string kHead = "strategies = [\"ankle\", \"ankle+stepping\"]\n[gait]\nsteps = 6\n";

MaxPushSpec parse(const std::string& push, const std::string& max_push = "") {
  return parse_max_push_spec(kHead + "[push]\nstep = 3\n" + push + (max_push.empty() ? "" : "[max_push]\n" + max_push),
                             "m.toml");
}

}  // namespace

TEST_CASE("searches are numbered by strategy, then direction, then timing", "[max_push_spec]") {
  // Timings: the campaign's (step 3 SS 0.05 s), then step 2's SS at 0.125 and
  // 0.375 s and DS at 0.05 s, then step 3's likewise: 7.
  const MaxPushSpec spec =
      parse("direction_deg = [0, 90, 180]\n", "phase_steps = [2, 3]\nss_phases = 2\nds_phases = 1\n");
  REQUIRE(spec.timings.size() == 7);
  REQUIRE(spec.directions == std::vector<double>{0, 90, 180});
  CHECK(search_count(spec) == 2 * 3 * 7);
  std::size_t index = 0;
  for (std::size_t s = 0; s < 2; ++s)
    for (std::size_t d = 0; d < 3; ++d)
      for (std::size_t t = 0; t < 7; ++t, ++index) {
        const SearchPoint p = search_point(spec, index);
        INFO(index);
        CHECK(p.strategy == s);
        CHECK(p.direction == d);
        CHECK(p.timing == t);
      }
  const SearchPoint last = search_point(spec, 41);
  CHECK(last.strategy == 1);
  CHECK(last.direction == 2);
  CHECK(last.timing == 6);
}

TEST_CASE("the campaign's timing comes first, then the sampled instants of each step", "[max_push_spec]") {
  const MaxPushSpec spec = parse("direction_deg = 90\n", "phase_steps = [2, 3]\nss_phases = 2\nds_phases = 1\n");
  REQUIRE(spec.timings.size() == 7);
  CHECK(spec.timings[0].campaign);
  CHECK_FALSE(spec.timings[0].sampled);  // 0.05 s is not one of the sampled instants
  CHECK(spec.timings[0].at.step == 3);
  CHECK(spec.timings[0].at.support == Support::Single);
  CHECK(spec.timings[0].at.offset == 0.05);
  const struct {
    std::size_t step;
    Support support;
    double offset;
  } expected[] = {{2, Support::Single, 0.125}, {2, Support::Single, 0.375}, {2, Support::Double, 0.05},
                  {3, Support::Single, 0.125}, {3, Support::Single, 0.375}, {3, Support::Double, 0.05}};
  for (std::size_t k = 0; k < 6; ++k) {
    INFO(k);
    const PushTiming& t = spec.timings[k + 1];
    CHECK_FALSE(t.campaign);
    CHECK(t.sampled);
    CHECK(t.at.step == expected[k].step);
    CHECK(t.at.support == expected[k].support);
    CHECK(t.at.offset == expected[k].offset);
  }

  // The campaign's own instant among the sample: searched once, as both.
  const MaxPushSpec own = parse("offset = 0.125\ndirection_deg = 90\n", "ss_phases = 2\n");
  REQUIRE(own.timings.size() == 2);
  CHECK(own.timings[0].campaign);
  CHECK(own.timings[0].sampled);
  CHECK(own.timings[0].at.offset == 0.125);
  CHECK(own.timings[1].at.offset == 0.375);
  CHECK_FALSE(own.timings[1].campaign);
}

TEST_CASE("sampled offsets are rounded to 1 ns; plan_timings starts over", "[max_push_spec]") {
  MaxPushSpec spec = parse("direction_deg = 90\n");
  REQUIRE(spec.timings.size() == 1);
  CHECK_FALSE(spec.samples_phases());
  CHECK(spec.timings[0].sampled);  // without a sample, the campaign's timing is the sample
  spec.campaign.base.t_ss = 0.7;
  spec.ss_phases = 3;  // (k + 0.5) / 3 of 0.7 s: 0.11666..., 0.35, 0.58333...
  spec.ds_phases = 0;
  spec.phase_steps = {4};
  plan_timings(spec);
  REQUIRE(spec.timings.size() == 4);
  CHECK(spec.samples_phases());
  CHECK_FALSE(spec.timings[0].sampled);
  CHECK(spec.timings[1].at.step == 4);
  CHECK(spec.timings[1].at.offset == 0.116666667);
  CHECK(spec.timings[2].at.offset == 0.35);
  CHECK(spec.timings[3].at.offset == 0.583333333);
  plan_timings(spec);
  CHECK(spec.timings.size() == 4);
}

TEST_CASE("a search's episode has its strategy, direction, timing and impulse", "[max_push_spec]") {
  const MaxPushSpec spec =
      parse("direction_deg = [90, 270]\nduration = 0.2\n", "phase_steps = [2]\nss_phases = 1\nds_phases = 1\n");
  REQUIRE(spec.timings.size() == 3);  // campaign's, step 2 SS 0.25 s, step 2 DS 0.05 s
  const SearchPoint p = search_point(spec, 5);
  CHECK(p.strategy == 0);
  CHECK(p.direction == 1);
  CHECK(p.timing == 2);
  const EpisodeSpec e = search_episode(spec, p, 17.25);
  REQUIRE(e.push);
  CHECK(e.strategy.stepping == Stepping::Off);
  CHECK(e.push->force.direction_deg == 270.0);
  CHECK(e.push->force.at.step == 2);
  CHECK(e.push->force.at.support == Support::Double);
  CHECK(e.push->force.at.offset == 0.05);
  CHECK(e.push->force.impulse == 17.25);
  CHECK(e.push->force.duration == 0.2);
  CHECK(e.gait.steps == 6);

  const EpisodeSpec first = search_episode(spec, search_point(spec, 6), 1.0);
  CHECK(first.strategy.stepping == Stepping::SingleAndDouble);
  CHECK(first.push->force.direction_deg == 90.0);
  CHECK(first.push->force.at.step == 3);
  CHECK(first.push->force.at.offset == 0.05);
  CHECK(first.push->force.impulse == 1.0);
}
