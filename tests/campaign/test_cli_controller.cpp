// `controller` in a campaign file and `--controller` on run: the episodes run
// under that whole-body controller, campaign.json and manifest.json record it
// (and say nothing when neither sets one, so earlier folders keep their
// bytes), the flag and the key give the same results, a resume under another
// controller is refused, and a name that is no controller, or a controller on
// the lip engine, is exit 2 with nothing written.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "cli_run_helpers.hpp"

using Catch::Matchers::Contains;
using namespace dcmstress::test;
namespace fs = std::filesystem;

TEST_CASE("a campaign's controller: recorded, the same by key and by flag, refused on resume under another",
          "[cli][campaign][controller]") {
  const std::string plain = write_file("small.toml", kCampaign);
  const std::string with_qp = write_file("small-qp.toml", "controller = \"qp\"\n" + kCampaign);
  const fs::path id = scratch_dir() / "id", by_key = scratch_dir() / "qp-key", by_flag = scratch_dir() / "qp-flag";
  run_ok(plain, id, "-j 2");
  run_ok(with_qp, by_key, "-j 2");
  run_ok(plain, by_flag, "-j 2 --controller qp");
  CHECK_THAT(read_file(by_key / "campaign.json"), Contains("\"controller\": \"qp\""));
  CHECK_THAT(read_file(by_key / "manifest.json"), Contains("\"controller\": \"qp\""));
  CHECK(read_file(id / "campaign.json").find("controller") == std::string::npos);
  CHECK(read_file(id / "manifest.json").find("\"controller\"") == std::string::npos);
  CHECK(read_file(by_key / "episodes.csv") == read_file(by_flag / "episodes.csv"));
  CHECK(read_file(by_key / "episodes.csv") != read_file(id / "episodes.csv"));  // another controller ran

  const auto resume = run_cli("run " + shell_quote(plain) + " --out " + shell_quote(by_key) + " -q --resume");
  CHECK(resume.status == 2);
}

TEST_CASE("a campaign's controller that is none: exit 2 naming the line, nothing written",
          "[cli][campaign][controller]") {
  const std::string bad = write_file("small-bad.toml", "controller = \"mpc\"\n" + kCampaign);
  const fs::path out = scratch_dir() / "bad";
  const auto r = run_cli("run " + shell_quote(bad) + " --out " + shell_quote(out) + " -q");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("small-bad.toml:1") && Contains("controller: 'mpc' is not a whole-body controller") &&
                        Contains("allowed: inverse-dynamics, qp"));
  CHECK_FALSE(fs::exists(out));
  const auto flag = run_cli("run " + shell_quote(write_file("small.toml", kCampaign)) + " --out " + shell_quote(out) +
                            " -q --controller mpc");
  CHECK(flag.status == 2);
  CHECK_THAT(flag.err, Contains("--controller: 'mpc' is not a whole-body controller"));
  CHECK_FALSE(fs::exists(out));
  const auto lip = run_cli("run " + shell_quote(write_file("small.toml", kCampaign)) + " --out " + shell_quote(out) +
                           " -q --engine lip --controller qp");
  CHECK(lip.status == 2);
  CHECK_THAT(lip.err, Contains("controller: the lip engine has no whole-body controller"));
  CHECK_FALSE(fs::exists(out));
}
