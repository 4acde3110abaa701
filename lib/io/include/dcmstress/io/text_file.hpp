#pragma once
/// @file
/// Whole text files: read at once, written atomically, or appended to with
/// one write(2) (the journals).

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace dcmstress::io {

/// The longest file read_text_file reads by default (the formats' own limits: input_limits.hpp).
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{1} << 30;

/// The whole file, which may be at most `max_bytes` long (it is read no further).
/// @throws dcmstress::InputError naming the file and the system's reason if
///   it cannot be read, is a folder or is longer.
std::string read_text_file(const std::filesystem::path& file, std::size_t max_bytes = kMaxTextFileBytes);

/// Writes `text` to `file` atomically: to a sibling `<file>.part`, then renamed over `file`.
/// @throws std::system_error "writing FILE: <the system's reason>" if the
///   write or the rename fails; no .part is left then.
void write_file_atomically(const std::filesystem::path& file, std::string_view text);

/// Whether a system error of a file operation is the user's to fix (no
/// permission, a read-only or full file system, a file size limit, a path
/// that is a file or missing, ...), which the CLI reports as bad input (exit
/// status 2) rather than an internal error.
bool user_can_fix(const std::error_code& error);

/// Writes all of `text` to the open descriptor `fd` (retrying on EINTR and short writes).
/// @throws std::system_error naming `file`.
void write_all(int fd, std::string_view text, const std::filesystem::path& file);

}  // namespace dcmstress::io
