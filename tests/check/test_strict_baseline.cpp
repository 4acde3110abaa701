// Baselines (and results) are read strictly: NaN, infinite or negative
// rates, rates outside [0, 1] or their interval, counts that are not whole
// or do not add up, a NaN or infinite bin edge, and a repeated bin or
// max-push row are InputErrors naming the file and line (before, a corrupt
// baseline passed with exit 0, a NaN edge gave exit 3). Every committed
// recovery.csv and max_push.csv under results/ is read without an error.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "../input_error_message.hpp"
#include "dcmstress/check/push_check.hpp"
#include "dcmstress/check/rate_check.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::StartsWith;
using dcmstress::check::read_max_push_csv;
using dcmstress::check::read_recovery_csv;
using dcmstress::test::input_error_message;

namespace {

const std::string kHeader =
    "strategy,push.direction_deg_low,push.direction_deg_high,push.impulse_low,push.impulse_high,n,recovered,fell,"
    "error,rate,ci_low,ci_high\n";
const std::string kGood = "ankle,0,0,10,10,12,12,0,0,1.0000,0.7575,1.0000\n";
const std::string kMaxPushHeader =
    "strategy,direction_deg,step,support,offset,campaign_timing,phase_sample,max_recovered,min_fell,censored,"
    "tolerance,episodes,errors\n";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / ("dcmstress_strict_baseline_" + name);
  std::ofstream(file) << text;
  return file;
}

}  // namespace

TEST_CASE("a corrupt recovery.csv row is an InputError naming the file and line", "[strict_baseline]") {
  struct Case {
    std::string row, message;
  };
  const Case c = GENERATE(
      Case{"ankle,90,90,10,10,12,11,1,0,nan,0.6461,0.9851\n", ":3: rate: 'nan' is not a number"},
      Case{"ankle,90,90,10,10,12,11,1,0,inf,0.6461,0.9851\n", ":3: rate: 'inf'"},
      Case{"ankle,90,90,10,10,12,11,1,0,-0.5,0.6461,0.9851\n", ":3: rate: '-0.5'"},
      Case{"ankle,90,90,10,10,12,11,1,0,1.5,0.6461,0.9851\n", ":3: rate: '1.5'"},
      Case{"ankle,90,90,10,10,12,11,1,0,0.9167,0.95,0.9851\n", ":3: ci_low: '0.95'"},
      Case{"ankle,90,90,10,10,12,11,1,0,0.9167,0.6461,nan\n", ":3: ci_high: 'nan'"},
      Case{"ankle,90,90,10,10,12,11,1,0,0.5000,0.2,0.8\n", ":3: rate 0.5000 is not recovered / n"},
      Case{"ankle,90,90,10,10,12,11,2,0,0.9167,0.6461,0.9851\n", ":3: n 12 is not recovered 11"},
      Case{"ankle,90,90,10,10,12.5,11,1,0,0.9167,0.6461,0.9851\n", ":3: '12.5' is not a whole"},
      Case{"ankle,90,90,10,10,12,-1,1,0,0.9167,0.6461,0.9851\n", ":3: '-1' is not a whole"},
      Case{"ankle,nan,nan,10,10,12,11,1,0,0.9167,0.6461,0.9851\n", ":3: push.direction_deg_low: 'nan'"},
      Case{"ankle,90,inf,10,10,12,11,1,0,0.9167,0.6461,0.9851\n", ":3: push.direction_deg_high: 'inf'"},
      Case{"ankle,90,80,10,10,12,11,1,0,0.9167,0.6461,0.9851\n",
           ":3: push.direction_deg_high: '80' is not a number in [90"},
      Case{"ankle,90,,10,10,12,11,1,0,0.9167,0.6461,0.9851\n", ":3: push.direction_deg_low, "},
      Case{"ankle,0,0,10,10,12,12,0,0,1.0000,0.7575,1.0000\n", ":3: the row ankle,0,0,10,10 repeats the row on line 2"},
      Case{"ankle,90,90,10,10,0,0,0,3,0.5,0.1,0.9\n", ":3: rate, ci_low, ci_high: must be empty"},
      Case{",90,90,10,10,12,11,1,0,0.9167,0.6461,0.9851\n", ":3: strategy: empty"});
  CAPTURE(c.row);
  const fs::path file = write("recovery.csv", kHeader + kGood + c.row);
  std::string header;
  CHECK_THAT(input_error_message([&] { read_recovery_csv(file, header); }), StartsWith(file.string() + c.message));
}

TEST_CASE("bins without edges and bins without episodes are read", "[strict_baseline]") {
  const fs::path file =
      write("recovery-ok.csv",
            kHeader + kGood + "ankle,,,10,10,12,11,1,0,0.9167,0.6461,0.9851\nankle,5,5,,,0,0,0,2,,,\n");
  std::string header;
  CHECK(read_recovery_csv(file, header).size() == 3);
}

TEST_CASE("a corrupt max_push.csv row is an InputError naming the file and line", "[strict_baseline]") {
  const std::string good = "ankle,0,3,SS,0.05,1,1,17,18,none,1,8,0\n";
  struct Case {
    std::string row, message;
  };
  const Case c = GENERATE_COPY(Case{"ankle,90,3,SS,0.05,1,1,nan,18,none,1,8,0\n", ":3: max_recovered: 'nan'"},
                               Case{"ankle,90,3,SS,0.05,1,1,-3,18,none,1,8,0\n", ":3: max_recovered: '-3'"},
                               Case{"ankle,90,3,SS,0.05,1,1,17,18,none,inf,8,0\n", ":3: tolerance: 'inf'"},
                               Case{good, ":3: the row ankle,0,3,SS,0.05 repeats the row on line 2"});
  CAPTURE(c.row);
  const fs::path file = write("max_push.csv", kMaxPushHeader + good + c.row);
  CHECK_THAT(input_error_message([&] { read_max_push_csv(file); }), StartsWith(file.string() + c.message));
}

TEST_CASE("every committed recovery.csv and max_push.csv is read without an error", "[strict_baseline]") {
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator("results")) {
    const fs::path& file = entry.path();
    CAPTURE(file);
    std::string header;
    if (file.filename() == "recovery.csv") {
      CHECK_NOTHROW(read_recovery_csv(file, header));
      ++files;
    } else if (file.filename() == "max_push.csv") {
      CHECK_NOTHROW(read_max_push_csv(file));
      ++files;
    }
  }
  CHECK(files >= 5);
}
