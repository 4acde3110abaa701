// Campaign progress on stderr: quiet prints nothing, not even for the last
// episode; otherwise the last episode always prints its line, with the
// recovery rate of each strategy over the episodes that did not end in error.

#include <catch2/catch.hpp>

#include <string>

#include "dcmstress/campaign/campaign_progress.hpp"
#include "dcmstress/campaign/campaign_toml.hpp"
#include "dcmstress/test/stderr_capture.hpp"

using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;
using namespace dcmstress::campaign;
using dcmstress::episode::Outcome;
using dcmstress::test::captured_stderr;

namespace {

const CampaignSpec kSpec = parse_campaign_spec(
    "strategies = [\"ankle\", \"ankle+stepping\"]\nseed = 1\n[push]\nstep = 3\ndirection_deg = [90, 180]\n"
    "impulse = 10\n",
    "c.toml");

EpisodeRecord record(std::size_t strategy, Outcome outcome) {
  EpisodeRecord r;
  r.strategy = strategy;
  r.outcome = outcome;
  return r;
}

/// Feeds four results, the last one completing the run.
void feed(CampaignProgress& progress) {
  progress.on_result(record(0, Outcome::Recovered), 1, 4);
  progress.on_result(record(0, Outcome::Fell), 2, 4);
  progress.on_result(record(0, Outcome::Error), 3, 4);
  progress.on_result(record(1, Outcome::Recovered), 4, 4);
}

}  // namespace

TEST_CASE("quiet progress prints nothing to stderr", "[campaign_progress]") {
  const std::string err = captured_stderr([] {
    CampaignProgress progress(kSpec, true);
    feed(progress);
  });
  CHECK(err.empty());
}

TEST_CASE("progress prints the last episode's line with the rate of each strategy", "[campaign_progress]") {
  // stderr is a file here, not a terminal: plain lines, every 10 s and at the end.
  const std::string err = captured_stderr([] {
    CampaignProgress progress(kSpec, false);
    feed(progress);
  });
  CHECK_THAT(err, StartsWith("dcmstress run: 4/4 episodes, "));
  CHECK_THAT(err, EndsWith(" | ankle 50 % | ankle+stepping 100 %\n"));
}
