/// @file
/// `dcmstress check DIR --baseline FILE [--tolerance T] [--junit FILE]`: the
/// recovery rates of a campaign's results against a baseline recovery.csv
/// (baseline_check.hpp); exit status 3 on a regression, for nightly CI.

#include <iostream>
#include <string>

#include "commands.hpp"
#include "dcmstress/campaign/baseline_check.hpp"
#include "dcmstress/campaign/episode_output.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::app {
namespace {

struct CheckOptions {
  std::string dir, baseline, junit;
  double tolerance = 0.1;
};

void check(const CheckOptions& o) {
  if (!(o.tolerance >= 0.0 && o.tolerance <= 1.0)) throw InputError("--tolerance: must be in [0, 1] (a difference of recovery rates)");
  std::string results_header, baseline_header;
  const auto results = campaign::read_recovery_csv(std::filesystem::path(o.dir) / "recovery.csv", results_header);
  const auto baseline = campaign::read_recovery_csv(o.baseline, baseline_header);
  if (results_header != baseline_header)
    throw InputError(o.baseline + ":1: its bins are not those of " + o.dir + "/recovery.csv (another campaign's table?)");
  const auto outcomes = campaign::check_rates(results, baseline, o.tolerance);
  if (!o.junit.empty()) campaign::write_file_atomically(o.junit, campaign::junit_xml(outcomes, "dcmstress check " + o.dir));
  std::size_t failures = 0;
  for (const auto& outcome : outcomes) {
    if (outcome.passed) continue;
    ++failures;
    std::cout << "REGRESSION " << outcome.name << ": " << outcome.message << "\n";
  }
  std::cout << outcomes.size() - failures << " of " << outcomes.size() << " bins within tolerance " << o.tolerance << "\n";
  if (failures) throw ExitStatus(3, std::to_string(failures) + " bins regressed against " + o.baseline);
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Compare the recovery rates in DIR/recovery.csv with a baseline recovery.csv of the same campaign. A bin\n"
      "regresses when its rate is below the baseline's by more than --tolerance and the upper end of its Wilson\n"
      "95 % interval is below the baseline's rate too; a baseline bin missing from DIR fails. Exit status 3 on a\n"
      "regression, 0 otherwise.");
  cmd->add_option("dir", o->dir, "output folder of dcmstress run or merge")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--baseline", o->baseline, "baseline recovery.csv")->required()->check(CLI::ExistingFile);
  cmd->add_option("--tolerance", o->tolerance, "allowed drop of a bin's recovery rate (default 0.1)");
  cmd->add_option("--junit", o->junit, "also write the outcome of every bin as JUnit XML to this file");
  cmd->callback([o] { check(*o); });
}

}  // namespace dcmstress::app
