#include "dcmstress/campaign/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "append_file.hpp"
#include "dcmstress/input_error.hpp"
#include "strict_toml_table.hpp"

namespace dcmstress::campaign {
namespace {

/// The complete rows of a journal's text, and the length of the text they span.
std::vector<EpisodeRecord> parse_rows(const std::string& text, const std::filesystem::path& file, const CampaignSpec& spec,
                                      std::size_t& complete_length) {
  const std::string header = episodes_csv_header(spec);
  if (text.compare(0, header.size(), header) != 0)
    throw InputError(file.string() + ":1: the header is not this campaign's (another campaign's journal?)");
  std::vector<EpisodeRecord> records;
  std::size_t start = header.size();
  std::size_t line = 2;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1, ++line)
    records.push_back(parse_episodes_csv_row(spec, std::string_view(text).substr(start, end - start),
                                             file.string() + ":" + std::to_string(line)));
  complete_length = start;
  return records;
}

}  // namespace

void write_all(int fd, const std::string& text, const std::filesystem::path& file) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::system_error(errno, std::generic_category(), "writing " + file.string());
    written += static_cast<std::size_t>(n);
  }
}

Journal::Journal(std::filesystem::path file, const CampaignSpec& spec) : file_(std::move(file)), spec_(spec) {
  if (std::filesystem::exists(file_)) {
    std::size_t complete = 0;
    records_ = parse_rows(read_text_file(file_), file_, spec_, complete);
    std::filesystem::resize_file(file_, complete);
  }
  fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "opening " + file_.string());
  if (std::filesystem::file_size(file_) == 0) write_all(fd_, episodes_csv_header(spec_), file_);
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const EpisodeRecord& record) {
  const std::string row = episodes_csv_row(spec_, record);
  const std::lock_guard lock(mutex_);
  write_all(fd_, row, file_);
  records_.push_back(record);
}

std::vector<EpisodeRecord> read_journal(const std::filesystem::path& file, const CampaignSpec& spec) {
  std::size_t complete = 0;
  return parse_rows(read_text_file(file), file, spec, complete);
}

}  // namespace dcmstress::campaign
