#pragma once
/// @file
/// The fields of the project's CSV files: plain comma-separated values
/// without quoting, so a field never holds a comma, a quote or a line break;
/// numbers written as the shortest decimal that reads back exactly.

#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dcmstress::io {

/// The fields of one line between its commas ("a,,b" has three; "" has one, empty).
std::vector<std::string_view> split_fields(std::string_view line);

/// `text` with every comma, quote and line break replaced by a space, so it fits in one field.
std::string clean_field(std::string text);

/// The shortest decimal text that reads back as exactly `value`.
std::string round_trip_text(double value);

/// `value` with `digits` decimals (printf's %.*f), for tables a reader scans.
std::string fixed_text(double value, int digits);

/// The number `text` spells, the whole of it (no sign for unsigned types,
/// no spaces); nothing if it is empty, has other characters or is out of range.
template <typename T>
std::optional<T> parse_number(std::string_view text) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace dcmstress::io
