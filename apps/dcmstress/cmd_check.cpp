/// @file
/// `dcmstress check DIR --baseline FILE_OR_DIR [--tolerance T]
/// [--push-tolerance N] [--junit FILE]`: its flags mapped onto
/// check::check_command (check/check_command.hpp).

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "dcmstress/check/check_command.hpp"

namespace dcmstress::app {

void add_check_command(CLI::App& app) {
  auto o = std::make_shared<check::CheckRequest>();
  CLI::App* cmd = add_command(
      app, "check", "Compare a campaign's results with a baseline; exit status 3 on a regression (nightly CI)",
      "Compare a campaign's results in DIR with a baseline of the same campaign: --baseline is a folder holding\n"
      "recovery.csv and/or max_push.csv (e.g. an earlier output folder), or one such file. Recovery rates\n"
      "(recovery.csv of `run`): a bin regresses when its rate is below the baseline's by more than --tolerance\n"
      "and the upper end of its Wilson 95 % interval is below the baseline's rate too. Max pushes (max_push.csv\n"
      "of `max-push`): a strategy x direction x timing row regresses when its max_recovered is below the\n"
      "baseline's by more than --push-tolerance, by default max(2 x the search tolerance, 10 % of the baseline\n"
      "value). A baseline bin or row missing from DIR fails. Exit status 3 on a regression, 0 otherwise.");
  cmd->add_option("dir", o->dir, "output folder of dcmstress run, merge or max-push")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--baseline", o->baseline, "baseline folder, recovery.csv or max_push.csv")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--tolerance", o->tolerance, "allowed drop of a bin's recovery rate (default 0.1)");
  cmd->add_option("--push-tolerance", o->push_tolerance,
                  "allowed drop of a max push, N s (default: max(2 x search tolerance, 10 % of the baseline))");
  cmd->add_option("--junit", o->junit,
                  "also write the outcome of every bin and row as JUnit XML (one testsuite) to this file");
  cmd->callback([o] { check::check_command(*o, std::cout); });
}

}  // namespace dcmstress::app
