#include "dcmstress/executor/line_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "dcmstress/input_error.hpp"
#include "dcmstress/io/line_reader.hpp"
#include "dcmstress/io/text_file.hpp"

namespace dcmstress::executor {

JournalRows split_journal(const std::string& text, std::string_view header, const std::filesystem::path& file,
                          std::string_view mismatch) {
  if (text.compare(0, header.size(), header) != 0) throw InputError(file.string() + ":1: " + std::string(mismatch));
  JournalRows out;
  std::size_t start = header.size();
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    out.rows.emplace_back(text, start, end - start);
  out.complete_length = start;
  return out;
}

std::size_t scan_journal(const std::filesystem::path& file, std::string_view header, std::string_view mismatch,
                         const io::InputLimits& limits, const RowVisitor& visit) {
  const std::size_t complete = io::complete_lines_length(file);
  io::LineReader reader(file, complete, limits.max_line_length);
  const std::optional<std::string_view> first = reader.next();
  if (!first || header.substr(0, header.size() - (header.ends_with('\n') ? 1 : 0)) != *first)
    throw InputError(file.string() + ":1: " + std::string(mismatch));
  if (complete > limits.max_bytes)
    throw InputError(file.string() + ": " + std::to_string(complete) + " bytes is too large (allowed: at most " +
                     std::to_string(limits.max_bytes) + " bytes)");
  while (const std::optional<std::string_view> row = reader.next()) visit(*row, reader.line());
  return complete;
}

LineJournal::LineJournal(std::filesystem::path file, std::string header, std::string_view mismatch)
    : LineJournal(std::move(file), std::move(header), mismatch,
                  io::InputLimits{io::kMaxTextFileBytes, io::LineReader::kAll},
                  [this](std::string_view row, std::size_t) { previous_.emplace_back(row); }) {}

LineJournal::LineJournal(std::filesystem::path file, std::string header, std::string_view mismatch,
                         const io::InputLimits& limits, const RowVisitor& visit)
    : file_(std::move(file)) {
  if (std::filesystem::exists(file_) && std::filesystem::file_size(file_) > 0)
    std::filesystem::resize_file(file_, scan_journal(file_, header, mismatch, limits, visit));
  fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "opening " + file_.string());
  if (std::filesystem::file_size(file_) == 0) io::write_all(fd_, header, file_);
}

LineJournal::~LineJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void LineJournal::append(std::string_view row) {
  const std::lock_guard lock(mutex_);
  io::write_all(fd_, row, file_);
}

}  // namespace dcmstress::executor
