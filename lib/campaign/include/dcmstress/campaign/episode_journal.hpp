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

namespace dcmstress::campaign {

class EpisodeJournal {
 public:
  /// Opens `file` for appending, creating it with the header if missing, and
  /// reads the records already in it.
  /// @throws dcmstress::InputError naming the file and line if it holds
  ///   another campaign's header or a row that is not one of this campaign's.
  EpisodeJournal(std::filesystem::path file, const CampaignSpec& spec);

  /// Appends a row written by episodes_csv_row (thread-safe) and keeps its
  /// record; on disk when this returns.
  /// @throws dcmstress::InputError if it is not a row of this campaign (nothing is written then).
  void append(const std::string& row);

  /// The records so far, in journal order (not thread-safe against append()).
  const std::vector<EpisodeRecord>& records() const { return records_; }

 private:
  const CampaignSpec& spec_;
  executor::LineJournal journal_;
  std::mutex mutex_;
  std::vector<EpisodeRecord> records_;
};

/// The records of a journal file (merge): every complete row, read-only.
/// @throws dcmstress::InputError naming the file and line.
std::vector<EpisodeRecord> read_journal(const std::filesystem::path& file, const CampaignSpec& spec);

}  // namespace dcmstress::campaign
