#pragma once
/// @file
/// Whole text files: read at once, written atomically, or appended to with
/// one write(2) (the journals).

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace dcmstress::io {

/// The longest file read_text_file reads by default (the formats' own limits: input_limits.hpp).
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{1} << 30;

/// The whole file, which may be at most `max_bytes` long (it is read no further).
/// @throws dcmstress::InputError naming the file and the system's reason if
///   it cannot be read, is a folder or is longer.
std::string read_text_file(const std::filesystem::path& file, std::size_t max_bytes = kMaxTextFileBytes);

/// Writes `text` to `file` atomically: to a sibling `<file>.part`, then renamed over `file`.
/// @throws std::runtime_error naming the file if the write or the rename fails (no .part is left then).
void write_file_atomically(const std::filesystem::path& file, std::string_view text);

/// Writes all of `text` to the open descriptor `fd` (retrying on EINTR and short writes).
/// @throws std::system_error naming `file`.
void write_all(int fd, std::string_view text, const std::filesystem::path& file);

}  // namespace dcmstress::io
