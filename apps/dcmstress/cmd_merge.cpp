/// @file
/// `dcmstress merge DIR... --out DIR`: the shards of one campaign (each run
/// with --shard K/N) joined into the results of the whole campaign, the same
/// files as one run of it.

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dcmstress/campaign/campaign_output.hpp"
#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/campaign/campaign_toml.hpp"
#include "dcmstress/campaign/journal.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::app {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string out;
  bool force = false;
};

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": missing (not a campaign output folder?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void merge(const MergeOptions& o) {
  const fs::path first = o.inputs.front();
  const campaign::CampaignSpec spec = campaign::load_campaign_spec(first / "campaign.toml");
  const std::string identity = text_of(first / "campaign.json");
  std::map<std::size_t, campaign::EpisodeRecord> records;
  for (const fs::path dir : o.inputs) {
    if (text_of(dir / "campaign.json") != identity)
      throw InputError(dir.string() + "/campaign.json: not the campaign of " + first.string() + "/campaign.json");
    for (campaign::EpisodeRecord& r : campaign::read_journal(dir / "journal.csv", spec)) {
      const auto [it, inserted] = records.emplace(r.index, r);
      if (!inserted && campaign::episodes_csv_row(spec, it->second) != campaign::episodes_csv_row(spec, r))
        throw InputError(dir.string() + "/journal.csv: episode " + std::to_string(r.index) + " differs from the same episode in another folder");
    }
  }
  const std::size_t total = campaign::episode_count(spec);
  if (records.size() != total) {
    std::size_t missing = 0;
    while (records.count(missing)) ++missing;
    throw InputError("the folders hold " + std::to_string(records.size()) + " of the " + std::to_string(total) +
                     " episodes (first missing: " + std::to_string(missing) + "); merge every shard, each run to its end");
  }
  campaign::prepare_output_folder(o.out, spec, first / "campaign.toml",
                                  o.force ? campaign::ExistingResults::Replace : campaign::ExistingResults::Refuse);
  std::vector<campaign::EpisodeRecord> all;
  for (auto& [index, r] : records) all.push_back(std::move(r));
  {
    campaign::Journal journal(fs::path(o.out) / "journal.csv", spec);
    for (const campaign::EpisodeRecord& r : all) journal.append(r);
  }
  campaign::RunInfo info;
  info.command = "dcmstress merge";
  for (const std::string& dir : o.inputs) info.command += " " + dir;
  info.command += " --out " + o.out;
  info.started = info.ended = campaign::utc_now();
  info.report.total = info.report.done = total;
  campaign::write_manifest(o.out, spec, info);
  campaign::write_results(o.out, spec, all);
  std::cout << campaign::results_markdown(spec, all) << "Merged " << o.inputs.size() << " folders (" << total
            << " episodes) into " << o.out << "\n";
}

}  // namespace

void add_merge_command(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Join the output folders of the shards of one campaign (dcmstress run --shard K/N) into the results of\n"
      "the whole campaign: the same episodes.csv, recovery.csv, summary.json, report.md and plots as one run.");
  cmd->add_option("dirs", o->inputs, "output folders of the shards")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o->out, "output folder of the merged results")->required();
  cmd->add_flag("--force", o->force, "replace the campaign results in --out");
  cmd->callback([o] { merge(*o); });
}

}  // namespace dcmstress::app
