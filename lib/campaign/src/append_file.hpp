#pragma once
/// @file
/// Internal to lib/campaign: the whole of a text written to a file
/// descriptor (one write(2) unless the kernel splits it), for the journals.

#include <filesystem>
#include <string>

namespace dcmstress::campaign {

/// Writes all of `text` to `fd` (retrying on EINTR and short writes).
/// @throws std::system_error naming `file`.
void write_all(int fd, const std::string& text, const std::filesystem::path& file);

}  // namespace dcmstress::campaign
