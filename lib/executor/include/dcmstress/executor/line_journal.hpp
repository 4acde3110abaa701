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
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "dcmstress/io/input_limits.hpp"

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

/// Told of each complete row of a journal: the row without its line break, and its line number.
using RowVisitor = std::function<void(std::string_view row, std::size_t line)>;

/// Reads the complete rows of the journal `file` (those before its last line
/// break) through a fixed buffer, so in memory that does not grow with the
/// file, and shows each to `visit`; returns the length of that complete part.
/// @throws dcmstress::InputError "file:1: <mismatch>" unless it starts with
///   `header`, naming the file (and line) if the complete part or a line is
///   longer than `limits` allows, or what `visit` throws.
std::size_t scan_journal(const std::filesystem::path& file, std::string_view header, std::string_view mismatch,
                         const io::InputLimits& limits, const RowVisitor& visit);

class LineJournal {
 public:
  /// Opens `file` for appending, creating it with `header` (a line, its
  /// break included) if it is missing or empty; otherwise reads its
  /// complete rows (kept: previous()) and cuts off a torn last line.
  /// @throws dcmstress::InputError "file:1: <mismatch>" if it starts with another header.
  LineJournal(std::filesystem::path file, std::string header, std::string_view mismatch);
  /// The same, but the rows are shown to `visit` (scan_journal, within
  /// `limits`) instead of kept, and the file is changed only once every
  /// row has been visited without a throw.
  LineJournal(std::filesystem::path file, std::string header, std::string_view mismatch, const io::InputLimits& limits,
              const RowVisitor& visit);
  ~LineJournal();
  LineJournal(const LineJournal&) = delete;
  LineJournal& operator=(const LineJournal&) = delete;

  /// Appends a row (its line break included; thread-safe); on disk when this returns.
  void append(std::string_view row);

  /// The rows the file held when it was opened, without their line breaks
  /// (none when opened with a RowVisitor).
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
