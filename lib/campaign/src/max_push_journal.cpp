#include "dcmstress/campaign/max_push_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <string_view>
#include <system_error>

#include "append_file.hpp"
#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/input_error.hpp"
#include "strict_toml_table.hpp"

namespace dcmstress::campaign {
namespace {

constexpr std::string_view kHeader = "search,impulse,outcome,reason\n";

template <typename T>
bool parse(std::string_view text, T& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

TrialRecord parse_row(std::string_view line, std::size_t searches, const std::string& where) {
  const std::size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
  TrialRecord r;
  if (c == std::string_view::npos || !parse(line.substr(0, a), r.search) || r.search >= searches ||
      !parse(line.substr(a + 1, b - a - 1), r.impulse))
    throw InputError(where + ": not a row of this max-push search's journal");
  const std::string_view outcome = line.substr(b + 1, c - b - 1);
  if (outcome == "recovered") r.outcome = Outcome::Recovered;
  else if (outcome == "fell") r.outcome = Outcome::Fell;
  else if (outcome == "error") r.outcome = Outcome::Error;
  else throw InputError(where + ": outcome '" + std::string(outcome) + "' (allowed: recovered, fell, error)");
  r.reason = line.substr(c + 1);
  return r;
}

}  // namespace

MaxPushJournal::MaxPushJournal(std::filesystem::path file, std::size_t searches) : file_(std::move(file)) {
  if (std::filesystem::exists(file_)) {
    const std::string text = read_text_file(file_);
    if (text.compare(0, kHeader.size(), kHeader) != 0) throw InputError(file_.string() + ":1: not a max-push journal");
    std::size_t start = kHeader.size(), line = 2;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1, ++line)
      previous_.push_back(parse_row(std::string_view(text).substr(start, end - start), searches,
                                    file_.string() + ":" + std::to_string(line)));
    std::filesystem::resize_file(file_, start);
  }
  fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "opening " + file_.string());
  if (std::filesystem::file_size(file_) == 0) write_all(fd_, std::string(kHeader), file_);
}

MaxPushJournal::~MaxPushJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void MaxPushJournal::append(TrialRecord record) {
  std::replace_if(record.reason.begin(), record.reason.end(),
                  [](char c) { return c == ',' || c == '"' || c == '\n' || c == '\r'; }, ' ');
  const std::string row = std::to_string(record.search) + "," + round_trip_text(record.impulse) + "," +
                          std::string(to_string(record.outcome)) + "," + record.reason + "\n";
  const std::lock_guard lock(mutex_);
  write_all(fd_, row, file_);
}

}  // namespace dcmstress::campaign
