#pragma once
/// @file
/// Progress of a campaign on stderr: on a terminal one line redrawn at most
/// five times a second, else a plain line every 10 s: done/total,
/// episodes per second since this run started, ETA, and the running recovery
/// rate of each strategy over the episodes of this run.

#include <chrono>
#include <cstddef>
#include <vector>

#include "dcmstress/campaign/campaign_runner.hpp"
#include "dcmstress/campaign/campaign_spec.hpp"

namespace dcmstress::app {

class CampaignProgress : public campaign::RunObserver {
 public:
  explicit CampaignProgress(const campaign::CampaignSpec& spec, bool quiet);
  ~CampaignProgress() override;
  void on_episode(const campaign::EpisodeRecord& record, std::size_t done, std::size_t total) override;

 private:
  void print(std::size_t done, std::size_t total);

  using Clock = std::chrono::steady_clock;
  const campaign::CampaignSpec& spec_;
  bool quiet_, tty_;
  Clock::time_point start_ = Clock::now(), last_print_ = Clock::now();
  std::size_t ran_ = 0;
  std::vector<std::size_t> n_, recovered_;
  bool line_open_ = false;
};

}  // namespace dcmstress::app
