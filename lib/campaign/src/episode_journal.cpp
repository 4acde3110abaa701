#include "dcmstress/campaign/episode_journal.hpp"

#include "dcmstress/io/text_file.hpp"

namespace dcmstress::campaign {
namespace {

constexpr std::string_view kOtherCampaign = "the header is not this campaign's (another campaign's journal?)";

}  // namespace

EpisodeJournal::EpisodeJournal(std::filesystem::path file, const CampaignSpec& spec)
    : spec_(spec), journal_(std::move(file), episodes_csv_header(spec), kOtherCampaign) {
  const std::vector<std::string>& rows = journal_.previous();
  for (std::size_t k = 0; k < rows.size(); ++k)
    records_.push_back(parse_episodes_csv_row(spec_, rows[k], journal_.where(k)));
}

void EpisodeJournal::append(const std::string& row) {
  const std::string_view line = std::string_view(row).substr(0, row.size() - (row.ends_with('\n') ? 1 : 0));
  EpisodeRecord record = parse_episodes_csv_row(spec_, line, "the row of a finished episode");
  const std::lock_guard lock(mutex_);
  journal_.append(row);
  records_.push_back(std::move(record));
}

std::vector<EpisodeRecord> read_journal(const std::filesystem::path& file, const CampaignSpec& spec) {
  const executor::JournalRows read =
      executor::split_journal(io::read_text_file(file), episodes_csv_header(spec), file, kOtherCampaign);
  std::vector<EpisodeRecord> records;
  for (std::size_t k = 0; k < read.rows.size(); ++k)
    records.push_back(parse_episodes_csv_row(spec, read.rows[k], file.string() + ":" + std::to_string(k + 2)));
  return records;
}

}  // namespace dcmstress::campaign
