#pragma once
/// @file
/// The journal of a campaign run (journal.csv in the output folder): the
/// header of episodes.csv, then one row per finished episode in completion
/// order, each written with one write(2) as the episode finishes, so a
/// kill -9 loses at most the episodes still running (a torn last line is
/// dropped when the journal is opened again).

#include <filesystem>
#include <mutex>
#include <vector>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_record.hpp"

namespace dcmstress::campaign {

class Journal {
 public:
  /// Opens `file` for appending, creating it with the header if missing, and
  /// reads the records already in it.
  /// @throws dcmstress::InputError if it holds another campaign's rows.
  Journal(std::filesystem::path file, const CampaignSpec& spec);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// Appends a record (thread-safe); on disk when this returns.
  void append(const EpisodeRecord& record);

  /// The records so far, in journal order (not thread-safe against append()).
  const std::vector<EpisodeRecord>& records() const { return records_; }

 private:
  std::filesystem::path file_;
  const CampaignSpec& spec_;
  int fd_ = -1;
  std::mutex mutex_;
  std::vector<EpisodeRecord> records_;
};

/// The records of journal files (merge): every complete row, read-only.
std::vector<EpisodeRecord> read_journal(const std::filesystem::path& file, const CampaignSpec& spec);

}  // namespace dcmstress::campaign
