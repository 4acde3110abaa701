#pragma once
/// @file
/// The journal of a campaign run (journal.csv in the output folder): the
/// header of episodes.csv, then one episodes.csv row per finished episode in
/// completion order (executor/line_journal.hpp: one write(2) a row, a torn
/// last line dropped on reopening), read back as records.

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/executor/line_journal.hpp"
#include "dcmstress/executor/shard.hpp"

namespace dcmstress::campaign {

class EpisodeJournal {
 public:
  /// Reads the records already in `file` and checks them (each row's index
  /// of `shard` and seen once, its parameter columns the campaign's draws for
  /// that index, its metrics finite), then opens it for appending, creating
  /// it with the header if missing; nothing is changed in it before the checks pass.
  /// @throws dcmstress::InputError naming the file and line if it holds
  ///   another campaign's header or a row that is not one of this campaign's.
  EpisodeJournal(std::filesystem::path file, const CampaignSpec& spec, const executor::Shard& shard = {});

  /// Appends a row written by episodes_csv_row (thread-safe) and keeps its
  /// record; on disk when this returns.
  /// @throws dcmstress::InputError if it is not a row of this campaign (nothing is written then).
  void append(const std::string& row);

  /// The records so far, in journal order (not thread-safe against append()).
  const std::vector<EpisodeRecord>& records() const { return records_; }

 private:
  const CampaignSpec& spec_;
  std::vector<EpisodeRecord> records_;  ///< before journal_: read and checked before it opens the file
  executor::LineJournal journal_;
  std::mutex mutex_;
};

/// The records of a journal's text (its complete rows), checked as by
/// EpisodeJournal for `shard`; `file` names it in messages.
/// @throws dcmstress::InputError naming the file and line.
std::vector<EpisodeRecord> parse_journal(const std::string& text, const std::filesystem::path& file,
                                         const CampaignSpec& spec, const executor::Shard& shard);

/// The records of a journal file (merge): every complete row, read-only,
/// checked as by EpisodeJournal (any index of the campaign).
/// @throws dcmstress::InputError naming the file and line.
std::vector<EpisodeRecord> read_journal(const std::filesystem::path& file, const CampaignSpec& spec);

}  // namespace dcmstress::campaign
