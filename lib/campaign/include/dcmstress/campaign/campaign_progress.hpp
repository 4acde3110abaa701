#pragma once
/// @file
/// Progress of a campaign on stderr (executor/progress_line.hpp), with the
/// running recovery rate of each strategy over the episodes of this run.

#include <cstddef>
#include <vector>

#include "dcmstress/campaign/campaign_runner.hpp"
#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/executor/progress_line.hpp"

namespace dcmstress::campaign {

class CampaignProgress final : public RunObserver {
 public:
  CampaignProgress(const CampaignSpec& spec, bool quiet);
  void on_result(const EpisodeRecord& record, std::size_t done, std::size_t total) override;

 private:
  const CampaignSpec& spec_;
  executor::ProgressLine line_;
  std::vector<std::size_t> n_, recovered_;  ///< per strategy, `error` episodes left out
};

}  // namespace dcmstress::campaign
