#pragma once
/// @file
/// A text file read line by line through a fixed buffer, so that a file of
/// any length is read in bounded memory (the journals, the runs of an
/// external sort).

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace dcmstress::io {

class LineReader {
 public:
  static constexpr std::size_t kAll = std::numeric_limits<std::size_t>::max();
  /// Bytes read from the file at a time.
  static constexpr std::size_t kChunk = 65536;

  /// Opens `file` to read its first `length` bytes (kAll: all of it), whose
  /// lines may have at most `max_line_length` characters.
  /// @throws dcmstress::InputError naming the file and the system's reason if it cannot be opened.
  explicit LineReader(const std::filesystem::path& file, std::size_t length = kAll, std::size_t max_line_length = kAll);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// The next line without its break (a last line without one included),
  /// valid until the next call; none after the last.
  /// @throws dcmstress::InputError "file:line: the line has N characters
  ///   (allowed: at most M)", or naming the system's reason if reading fails.
  std::optional<std::string_view> next();
  /// The number (from 1) of the line next() returned last.
  std::size_t line() const { return line_; }

 private:
  /// Appends up to kChunk more bytes to buffer_; false at the end of what is read.
  bool fill();
  /// The line [begin_, stop), the next one from next_begin.
  std::optional<std::string_view> take(std::size_t stop, std::size_t next_begin);
  [[noreturn]] void throw_too_long(std::size_t length_so_far);

  std::filesystem::path file_;
  int fd_ = -1;
  std::size_t left_;  ///< bytes still to read from the file
  std::size_t max_line_length_;
  std::string buffer_;
  std::size_t begin_ = 0;  ///< of the unread part of buffer_
  std::size_t line_ = 0;
};

/// The length of the part of `file` up to the end of its last line break (0 if it has none).
/// @throws dcmstress::InputError naming the file if it cannot be read.
std::size_t complete_lines_length(const std::filesystem::path& file);

}  // namespace dcmstress::io
