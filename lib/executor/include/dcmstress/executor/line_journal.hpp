#pragma once
/// @file
/// An append-only journal of text rows (journal.csv of `run`,
/// max_push_journal.csv of `max-push`): a header line, then one row per
/// finished task in completion order, each written with one write(2) as the
/// task finishes, so a kill -9 loses at most the tasks still running. A torn
/// last line (no line break) is dropped when the journal is opened again.
/// What a row means is the caller's: the journal only keeps lines.

#include <cstddef>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace dcmstress::executor {

/// The rows of a journal's text after its header, and where they end.
struct JournalRows {
  std::vector<std::string> rows;    ///< complete rows, without their line breaks; row k is on line k + 2
  std::size_t complete_length = 0;  ///< characters of the text up to the end of the last complete row
};

/// Splits a journal's text.
/// @throws dcmstress::InputError "file:1: <mismatch>" unless the text starts with `header`.
JournalRows split_journal(const std::string& text, std::string_view header, const std::filesystem::path& file,
                          std::string_view mismatch);

class LineJournal {
 public:
  /// Opens `file` for appending, creating it with `header` (a line, its
  /// break included) if it is missing or empty; otherwise reads its
  /// complete rows and cuts off a torn last line.
  /// @throws dcmstress::InputError "file:1: <mismatch>" if it starts with another header.
  LineJournal(std::filesystem::path file, std::string header, std::string_view mismatch);
  ~LineJournal();
  LineJournal(const LineJournal&) = delete;
  LineJournal& operator=(const LineJournal&) = delete;

  /// Appends a row (its line break included; thread-safe); on disk when this returns.
  void append(std::string_view row);

  /// The rows the file held when it was opened, without their line breaks.
  const std::vector<std::string>& previous() const { return previous_; }
  /// "file:line" of previous()[k], for messages.
  std::string where(std::size_t k) const { return file_.string() + ":" + std::to_string(k + 2); }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  std::mutex mutex_;
  std::vector<std::string> previous_;
};

}  // namespace dcmstress::executor
