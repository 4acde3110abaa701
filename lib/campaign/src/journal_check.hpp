#pragma once
/// @file
/// Internal to lib/campaign: the checks a journal's rows pass before a run
/// is resumed (or merged) from them. A journal that parses can still be
/// wrong (edited, copied from another shard, or written by an older build of
/// another campaign file); every row must be one this campaign would write.

#include <cstddef>
#include <string>
#include <unordered_map>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/executor/shard.hpp"

namespace dcmstress::campaign {

class JournalCheck {
 public:
  JournalCheck(const CampaignSpec& spec, const executor::Shard& shard) : spec_(spec), shard_(shard) {}

  /// Checks the record of the row at `where` ("file:line"): its index is of
  /// the shard and was not seen before, its strategy and parameter columns
  /// are the campaign's own for that index (campaign_plan.hpp's draws), and
  /// its metrics are finite and not negative.
  /// @throws dcmstress::InputError "where: what; <how to fix it>".
  void check(const EpisodeRecord& record, const std::string& where);

 private:
  const CampaignSpec& spec_;
  executor::Shard shard_;
  std::unordered_map<std::size_t, std::string> seen_;  ///< index -> where
};

}  // namespace dcmstress::campaign
