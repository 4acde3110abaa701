#pragma once
/// @file
/// Whole text files: read at once, written atomically, or appended to with
/// one write(2) (the journals).

#include <filesystem>
#include <string>
#include <string_view>

namespace dcmstress::io {

/// The whole file.
/// @throws dcmstress::InputError naming the file if it cannot be read or is a folder.
std::string read_text_file(const std::filesystem::path& file);

/// Writes `text` to `file` atomically: to a sibling `<file>.part`, then renamed over `file`.
/// @throws std::runtime_error naming the file if the write or the rename fails (no .part is left then).
void write_file_atomically(const std::filesystem::path& file, std::string_view text);

/// Writes all of `text` to the open descriptor `fd` (retrying on EINTR and short writes).
/// @throws std::system_error naming `file`.
void write_all(int fd, std::string_view text, const std::filesystem::path& file);

}  // namespace dcmstress::io
