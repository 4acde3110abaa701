/// @file
/// `dcmstress merge DIR... --out DIR`: its flags mapped onto
/// campaign::merge_command (campaign/merge_command.hpp).

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dcmstress/campaign/merge_command.hpp"

namespace dcmstress::app {
namespace {

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string out;
  bool force = false;
};

}  // namespace

void add_merge_command(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = add_command(
      app, "merge", "Join the output folders of a campaign's shards into the results of the whole campaign",
      "Join the output folders of the shards of one campaign (dcmstress run --shard K/N) into the results of\n"
      "the whole campaign: the same episodes.csv, recovery.csv, summary.json, report.md and plots as one run.");
  cmd->add_option("dirs", o->inputs, "output folders of the shards")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o->out, "output folder of the merged results")->required();
  cmd->add_flag("--force", o->force, "replace the campaign results in --out");
  cmd->callback([o] {
    const std::vector<std::filesystem::path> inputs(o->inputs.begin(), o->inputs.end());
    campaign::merge_command(inputs, o->out, o->force, std::cout);
  });
}

}  // namespace dcmstress::app
