#pragma once
/// @file
/// The bounds every text input is checked against before it is parsed, so
/// that no file can exhaust the stack (deep nesting) or the memory (size):
/// file size, line length, and for TOML and XML the nesting depth.

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace dcmstress::io {

/// The limits of one input format.
struct InputLimits {
  std::size_t max_bytes = 0;        ///< whole file
  std::size_t max_line_length = 0;  ///< characters of one line, its break excluded
  std::size_t max_depth = 0;        ///< nesting (TOML: tables, key parts, arrays, inline tables; XML: elements)
  std::size_t max_elements = 0;     ///< XML elements (0: not counted)
};

/// Campaign, episode, max-push and robot files.
inline constexpr InputLimits kTomlLimits{1u << 20, 10000, 32, 0};
/// Footstep files and the baselines of `check`.
inline constexpr InputLimits kCsvLimits{16u << 20, 10000, 0, 0};
/// Journals (journal.csv, max_push_journal.csv): one row per episode.
inline constexpr InputLimits kJournalLimits{1u << 30, 10000, 0, 0};
/// URDF files.
inline constexpr InputLimits kUrdfLimits{16u << 20, 1u << 20, 64, 100000};

/// Checks the size of `text` and the length of each of its lines.
/// @throws dcmstress::InputError "file: ..." or "file:line: ..." naming the limit.
void check_size_and_lines(std::string_view text, const std::filesystem::path& file, const InputLimits& limits);

}  // namespace dcmstress::io
