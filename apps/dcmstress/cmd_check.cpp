/// @file
/// `dcmstress check DIR --baseline FILE_OR_DIR [--tolerance T]
/// [--push-tolerance N] [--junit FILE]`: the recovery rates and the max
/// pushes of a campaign's results against a baseline (baseline_check.hpp);
/// exit status 3 on a regression, for nightly CI.

#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dcmstress/campaign/baseline_check.hpp"
#include "dcmstress/campaign/episode_output.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::app {
namespace {

namespace fs = std::filesystem;

struct CheckOptions {
  std::string dir, baseline, junit;
  double tolerance = 0.1;
  std::optional<double> push_tolerance;
};

/// The baseline's recovery.csv and max_push.csv: a folder holding either or
/// both, or one file (told apart by its header).
struct Baseline {
  std::optional<fs::path> rates, pushes;
};

Baseline baseline_files(const fs::path& baseline) {
  Baseline b;
  if (fs::is_directory(baseline)) {
    if (fs::exists(baseline / "recovery.csv")) b.rates = baseline / "recovery.csv";
    if (fs::exists(baseline / "max_push.csv")) b.pushes = baseline / "max_push.csv";
    if (!b.rates && !b.pushes) throw InputError("--baseline " + baseline.string() + ": holds neither recovery.csv nor max_push.csv");
  } else if (campaign::is_max_push_csv(baseline)) {
    b.pushes = baseline;
  } else {
    b.rates = baseline;
  }
  return b;
}

/// The file of DIR to compare with a baseline file.
fs::path results_file(const CheckOptions& o, const char* name, const fs::path& baseline) {
  const fs::path file = fs::path(o.dir) / name;
  if (!fs::exists(file)) throw InputError(o.dir + ": has no " + name + " to compare with the baseline " + baseline.string());
  return file;
}

/// Prints the regressions and a count; the number of failures.
std::size_t report(const std::vector<campaign::CheckOutcome>& outcomes, const std::string& what) {
  std::size_t failures = 0;
  for (const auto& outcome : outcomes) {
    if (outcome.passed) continue;
    ++failures;
    std::cout << "REGRESSION " << outcome.name << ": " << outcome.message << "\n";
  }
  std::cout << outcomes.size() - failures << " of " << outcomes.size() << " " << what << "\n";
  return failures;
}

void check(const CheckOptions& o) {
  if (!(o.tolerance >= 0.0 && o.tolerance <= 1.0)) throw InputError("--tolerance: must be in [0, 1] (a difference of recovery rates)");
  if (o.push_tolerance && !(*o.push_tolerance >= 0.0)) throw InputError("--push-tolerance: must be >= 0 (N s)");
  const Baseline baseline = baseline_files(o.baseline);
  std::vector<campaign::CheckOutcome> rates, pushes;
  if (baseline.rates) {
    std::string results_header, baseline_header;
    const auto results = campaign::read_recovery_csv(results_file(o, "recovery.csv", *baseline.rates), results_header);
    const auto base = campaign::read_recovery_csv(*baseline.rates, baseline_header);
    if (results_header != baseline_header)
      throw InputError(baseline.rates->string() + ":1: its bins are not those of " + o.dir + "/recovery.csv (another campaign's table?)");
    rates = campaign::check_rates(results, base, o.tolerance);
  }
  if (baseline.pushes) {
    const auto results = campaign::read_max_push_csv(results_file(o, "max_push.csv", *baseline.pushes));
    pushes = campaign::check_max_pushes(results, campaign::read_max_push_csv(*baseline.pushes), o.push_tolerance);
  }
  std::vector<campaign::CheckOutcome> all = rates;
  all.insert(all.end(), pushes.begin(), pushes.end());
  if (!o.junit.empty()) campaign::write_file_atomically(o.junit, campaign::junit_xml(all, "dcmstress check " + o.dir));
  std::size_t failures = 0;
  std::ostringstream tolerance;
  tolerance << o.tolerance;
  if (baseline.rates) failures += report(rates, "bins within tolerance " + tolerance.str());
  if (baseline.pushes) failures += report(pushes, "max pushes within the allowed drop");
  if (failures) throw ExitStatus(3, std::to_string(failures) + " regressions against " + o.baseline);
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Compare a campaign's results in DIR with a baseline of the same campaign: --baseline is a folder holding\n"
      "recovery.csv and/or max_push.csv (e.g. an earlier output folder), or one such file. Recovery rates\n"
      "(recovery.csv of `run`): a bin regresses when its rate is below the baseline's by more than --tolerance\n"
      "and the upper end of its Wilson 95 % interval is below the baseline's rate too. Max pushes (max_push.csv\n"
      "of `max-push`): a strategy x direction x timing row regresses when its max_recovered is below the\n"
      "baseline's by more than --push-tolerance, by default max(2 x the search tolerance, 10 % of the baseline\n"
      "value). A baseline bin or row missing from DIR fails. Exit status 3 on a regression, 0 otherwise.");
  cmd->add_option("dir", o->dir, "output folder of dcmstress run, merge or max-push")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--baseline", o->baseline, "baseline folder, recovery.csv or max_push.csv")->required()->check(CLI::ExistingPath);
  cmd->add_option("--tolerance", o->tolerance, "allowed drop of a bin's recovery rate (default 0.1)");
  cmd->add_option("--push-tolerance", o->push_tolerance,
                  "allowed drop of a max push, N s (default: max(2 x search tolerance, 10 % of the baseline))");
  cmd->add_option("--junit", o->junit, "also write the outcome of every bin and row as JUnit XML (one testsuite) to this file");
  cmd->callback([o] { check(*o); });
}

}  // namespace dcmstress::app
