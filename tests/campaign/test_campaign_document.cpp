// Reading a parsed campaign file for a command: the extras callback gets the
// top-level table (after the campaign is read, and not when it is bad), and
// max-push refuses [table], samples, a swing disturbance and a missing push
// with the documented messages.

#include <catch2/catch.hpp>

#include <string>

#include <toml++/toml.h>

#include "../input_error_message.hpp"
#include "dcmstress/campaign/campaign_document.hpp"
#include "dcmstress/io/strict_toml_table.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::campaign;
using dcmstress::io::StrictTomlTable;
using dcmstress::test::input_error_message;

namespace {

const std::string kRun =
    "strategies = [\"ankle\"]\nseed = 4\n[push]\nstep = 3\ndirection_deg = [90, 180]\nimpulse = 10\n";
const std::string kMaxPush = "strategies = [\"ankle\"]\n[push]\nstep = 3\ndirection_deg = [90, 180]\n";

CampaignSpec read(const std::string& text, CampaignCommand command, const CampaignExtras& extras = {}) {
  return read_campaign_document(dcmstress::io::parse_toml(text, "c.toml"), "c.toml", command, extras);
}

std::string max_push_error(const std::string& text) {
  return input_error_message([&] { read(text, CampaignCommand::MaxPush); });
}

}  // namespace

TEST_CASE("the extras callback receives the top-level table once the campaign is read", "[campaign_document]") {
  int calls = 0;
  double tolerance = 0.0;
  std::string where;
  const CampaignSpec spec =
      read(kMaxPush + "[max_push]\ntolerance = 2.5\n", CampaignCommand::MaxPush, [&](StrictTomlTable& root) {
        ++calls;
        CHECK(root.has("strategies"));
        CHECK(root.has("push"));
        REQUIRE(root.has("max_push"));
        where = root.where("max_push");
        tolerance = root.table("max_push", {"tolerance"}).number("tolerance", 0.0, 100.0, "N s", true);
      });
  CHECK(calls == 1);
  CHECK(tolerance == 2.5);
  CHECK(where == "c.toml:5: max_push");
  CHECK(spec.strategies.size() == 1);
  CHECK(spec.parameters.size() == 5);  // no push.impulse for max-push

  calls = 0;
  const CampaignSpec run = read(kRun, CampaignCommand::Run, [&](StrictTomlTable& root) {
    ++calls;
    CHECK_FALSE(root.has("max_push"));
    CHECK(root.where("seed") == "c.toml:2: seed");
  });
  CHECK(calls == 1);
  CHECK(run.seed == 4);
  CHECK(run.parameters.size() == 6);

  calls = 0;
  CHECK_THAT(input_error_message(
                 [&] { read("samples = 0\n" + kRun, CampaignCommand::Run, [&](StrictTomlTable&) { ++calls; }); }),
             Contains("c.toml:1: samples: 0 is out of range"));
  CHECK(calls == 0);

  // The callback's own errors name file, line and key as the campaign's do.
  CHECK(input_error_message([&] {
          read(kRun, CampaignCommand::Run, [](StrictTomlTable& root) { root.error("seed", "not today"); });
        }) == "c.toml:2: seed: not today");
}

TEST_CASE("max-push refuses [table], samples and a swing disturbance with the documented messages",
          "[campaign_document]") {
  CHECK(max_push_error(kMaxPush + "[table]\nx = \"push.direction_deg\"\n") ==
        "c.toml:5: table: not used by max-push (its results are per strategy, direction and push timing)");
  CHECK(max_push_error("samples = 3\n" + kMaxPush) ==
        "c.toml:1: samples: not used by max-push (no distributions; the push timings to sample go in [max_push])");
  CHECK_THAT(max_push_error(kMaxPush + "[swing_disturbance]\nstep = 3\ndirection_deg = 0\nimpulse = 5\n"),
             Contains("c.toml:5: swing_disturbance: not supported by max-push"));
  CHECK_THAT(max_push_error("strategies = [\"ankle\"]\n"),
             Contains("push: missing: max-push searches the impulse of a [push]"));
  CHECK_THAT(max_push_error(kMaxPush + "impulse = 10\n"),
             Contains("c.toml:5: push.impulse: not used by max-push, which searches the impulse"));
  // The same [table] and samples are fine for run.
  const CampaignSpec run = read("samples = 3\n" + kRun + "[table]\nx = \"push.direction_deg\"\n", CampaignCommand::Run);
  CHECK(run.samples == 3);
  CHECK(run.x.parameter == "push.direction_deg");
}
