#include "dcmstress/campaign/campaign_progress.hpp"

#include <cstdio>
#include <string>

#include "dcmstress/control/strategy.hpp"

namespace dcmstress::campaign {

CampaignProgress::CampaignProgress(const CampaignSpec& spec, bool quiet)
    : spec_(spec),
      line_("dcmstress run", "episodes", quiet),
      n_(spec.strategies.size()),
      recovered_(spec.strategies.size()) {}

void CampaignProgress::on_result(const EpisodeRecord& record, std::size_t done, std::size_t total) {
  if (record.outcome != episode::Outcome::Error) {
    ++n_[record.strategy];
    if (record.outcome == episode::Outcome::Recovered) ++recovered_[record.strategy];
  }
  std::string rates;
  char buffer[96];
  for (std::size_t s = 0; s < n_.size(); ++s) {
    std::snprintf(buffer, sizeof buffer, " | %s %.0f %%", control::strategy_name(spec_.strategies[s]).c_str(),
                  n_[s] ? 100.0 * static_cast<double>(recovered_[s]) / static_cast<double>(n_[s]) : 0.0);
    rates += buffer;
  }
  line_.finished(done, total, rates);
}

}  // namespace dcmstress::campaign
