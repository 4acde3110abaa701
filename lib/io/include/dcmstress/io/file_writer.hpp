#pragma once
/// @file
/// A file written through a fixed buffer, so that a file of any length is
/// written in bounded memory: directly (the runs of an external sort) or
/// atomically, to a sibling `<file>.part` renamed over `file` at the end
/// (episodes.csv), as write_file_atomically does for a text held whole.

#include <filesystem>
#include <string>
#include <string_view>

namespace dcmstress::io {

class FileWriter {
 public:
  enum class Mode {
    Direct,  ///< `file` created or truncated
    Append,  ///< `file` created or appended to
    Atomic,  ///< `<file>.part`, renamed over `file` by commit()
  };
  /// Bytes kept before a write(2).
  static constexpr std::size_t kBuffer = 65536;

  /// Opens the file `mode` names.
  /// @throws std::system_error "writing FILE: <the system's reason>".
  FileWriter(std::filesystem::path file, Mode mode);
  /// Closes the file; an Atomic one never committed is removed (its `file` untouched).
  ~FileWriter();
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  /// @throws std::system_error "writing FILE: <the system's reason>".
  void write(std::string_view text);
  /// Writes what is buffered and closes the file; an Atomic one is then renamed over `file`.
  /// @throws std::system_error "writing FILE: <the system's reason>"; an Atomic `.part` is removed then.
  void commit();

 private:
  void flush();

  std::filesystem::path file_, written_;  ///< written_: file_ or its .part
  Mode mode_;
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace dcmstress::io
