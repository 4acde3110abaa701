#pragma once
/// @file
/// Internal to lib/campaign: the checks a journal's rows pass before a run
/// is resumed (or merged) from them. A journal that parses can still be
/// wrong (edited, copied from another shard, or written by an older build of
/// another campaign file); every row must be one this campaign would write.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/executor/shard.hpp"

namespace dcmstress::campaign {

class JournalCheck {
 public:
  /// `first_row` gives "file:line" of the first row of an episode, for the
  /// message on a second one (a search, so that only a bit per episode is kept).
  JournalCheck(const CampaignSpec& spec, const executor::Shard& shard,
               std::function<std::string(std::size_t index)> first_row);

  /// Checks the record of the row at `where` ("file:line"): its index is of
  /// the shard and was not seen before, its strategy and parameter columns
  /// are the campaign's own for that index (campaign_plan.hpp's draws), and
  /// its metrics are finite and not negative.
  /// @throws dcmstress::InputError "where: what; <how to fix it>".
  void check(const EpisodeRecord& record, const std::string& where);

 private:
  const CampaignSpec& spec_;
  executor::Shard shard_;
  std::function<std::string(std::size_t)> first_row_;
  std::vector<bool> seen_;  ///< by episode index
};

}  // namespace dcmstress::campaign
