/// @file
/// Writes a complete, valid journal.csv of a campaign without simulating:
/// every episode's parameters are the campaign's own draws (case_values) and
/// its result is a fake, a deterministic function of the episode index, so
/// that `dcmstress run --resume` on it runs nothing and writes every result
/// (bench/journal-rss.sh measures its peak memory). It writes the folder's
/// campaign.json too, which --resume requires.
///
///   synthetic_journal CAMPAIGN.toml FOLDER

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "dcmstress/campaign/campaign_output.hpp"
#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/campaign/campaign_toml.hpp"
#include "dcmstress/campaign/counter_random.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/episode/episode_result.hpp"

namespace {

using namespace dcmstress;

/// Episodes are written in blocks of this many, each in reverse index order.
constexpr std::size_t kBlock = 1000;

/// A fake result: recovered with a probability that falls with the episode's
/// index parity (two strategies differ), every indicator present; one
/// episode in 97 is an error.
episode::EpisodeResult fake_result(std::size_t index) {
  campaign::CounterRandom random(16, index);
  episode::EpisodeResult r;
  const double u = random.uniform();
  const bool recovered = u < (index % 2 ? 0.7 : 0.4);
  r.outcome =
      index % 97 == 5 ? episode::Outcome::Error : (recovered ? episode::Outcome::Recovered : episode::Outcome::Fell);
  r.reason = r.outcome == episode::Outcome::Error ? "synthetic error" : (recovered ? "walk_completed" : "pelvis_low");
  if (r.outcome == episode::Outcome::Fell) r.fall_time = random.uniform(2.8, 4.0);
  r.end_time = r.fall_time.value_or(6.8);
  r.steps_completed = recovered ? 7 : 3;
  r.max_dcm_error = random.uniform(0.0, 0.2);
  r.rms_dcm_error = random.uniform(0.0, 0.05);
  r.max_step_adjustment = index % 2 ? random.uniform(0.0, 0.3) : 0.0;
  if (recovered) r.indicators.time_to_recover = random.uniform(0.0, 1.5);
  r.indicators.recovery_steps = static_cast<int>(random.next() % 3);
  r.indicators.peak_torque_fraction = random.uniform(0.2, 1.2);
  r.indicators.joint_work = random.uniform(50.0, 400.0);
  r.indicators.max_torso_tilt = random.uniform(0.0, 0.6);
  r.indicators.min_cop_margin = random.uniform(-0.02, 0.06);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fputs("usage: synthetic_journal CAMPAIGN.toml FOLDER\n", stderr);
    return 2;
  }
  try {
    const campaign::CampaignSpec spec = campaign::load_campaign_spec(argv[1]);
    const std::filesystem::path folder = argv[2];
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "campaign.json", std::ios::binary) << campaign::resolved_campaign_json(spec);
    std::ofstream out(folder / "journal.csv", std::ios::binary);
    out << campaign::episodes_csv_header(spec);
    const std::size_t strategies = spec.strategies.size();
    const std::size_t total = campaign::episode_count(spec);
    for (std::size_t block = 0; block < total; block += kBlock)  // not in index order, as a real journal
      for (std::size_t k = std::min(total, block + kBlock); k-- > block;)
        out << campaign::episodes_csv_row(spec, campaign::make_record(k, k % strategies,
                                                                      campaign::case_values(spec, k / strategies),
                                                                      fake_result(k)));
    out.close();
    if (!out) throw std::runtime_error("writing " + (folder / "journal.csv").string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "synthetic_journal: %s\n", e.what());
    return 2;
  }
  return 0;
}
