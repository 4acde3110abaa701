#include "dcmstress/campaign/episode_journal.hpp"

#include "dcmstress/io/input_limits.hpp"
#include "dcmstress/io/text_file.hpp"
#include "journal_check.hpp"

namespace dcmstress::campaign {
namespace {

constexpr std::string_view kOtherCampaign = "the header is not this campaign's (another campaign's journal?)";

std::vector<EpisodeRecord> existing_records(const std::filesystem::path& file, const CampaignSpec& spec,
                                            const executor::Shard& shard) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec) || std::filesystem::file_size(file, ec) == 0) return {};
  return parse_journal(io::read_text_file(file, io::kJournalLimits.max_bytes), file, spec, shard);
}

}  // namespace

std::vector<EpisodeRecord> parse_journal(const std::string& text, const std::filesystem::path& file,
                                         const CampaignSpec& spec, const executor::Shard& shard) {
  const executor::JournalRows read = executor::split_journal(text, episodes_csv_header(spec), file, kOtherCampaign);
  io::check_size_and_lines(std::string_view(text).substr(0, read.complete_length), file, io::kJournalLimits);
  JournalCheck check(spec, shard);
  std::vector<EpisodeRecord> records;
  for (std::size_t k = 0; k < read.rows.size(); ++k) {
    const std::string where = file.string() + ":" + std::to_string(k + 2);
    records.push_back(parse_episodes_csv_row(spec, read.rows[k], where));
    check.check(records.back(), where);
  }
  return records;
}

EpisodeJournal::EpisodeJournal(std::filesystem::path file, const CampaignSpec& spec, const executor::Shard& shard)
    : spec_(spec),
      records_(existing_records(file, spec, shard)),
      journal_(std::move(file), episodes_csv_header(spec), kOtherCampaign) {}

void EpisodeJournal::append(const std::string& row) {
  const std::string_view line = std::string_view(row).substr(0, row.size() - (row.ends_with('\n') ? 1 : 0));
  EpisodeRecord record = parse_episodes_csv_row(spec_, line, "the row of a finished episode");
  const std::lock_guard lock(mutex_);
  journal_.append(row);
  records_.push_back(std::move(record));
}

std::vector<EpisodeRecord> read_journal(const std::filesystem::path& file, const CampaignSpec& spec) {
  return parse_journal(io::read_text_file(file, io::kJournalLimits.max_bytes), file, spec, executor::Shard{});
}

}  // namespace dcmstress::campaign
