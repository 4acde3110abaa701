#pragma once
/// @file
/// Internal to lib/check: the lines of a result CSV and its numbers, and
/// rows looked up by their key.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"

namespace dcmstress::check {

/// The lines of a file, without their line breaks (a last empty line is not one).
std::vector<std::string> read_lines(const std::filesystem::path& file);

/// The number in a field; an InputError naming `where` otherwise.
template <typename T>
T field_number(std::string_view text, const std::string& where) {
  const std::optional<T> value = io::parse_number<T>(text);
  if (!value)
    throw InputError(where + ": '" + std::string(text) + "' is not " +
                     (std::is_integral_v<T> ? "a whole number >= 0" : "a number"));
  return *value;
}

/// A finite number in [lower, upper] in the column `column` of a field; an
/// InputError "where: column: ... (allowed: ...)" otherwise.
double field_in_range(std::string_view text, const std::string& where, std::string_view column, double lower,
                      double upper);

/// A row's key that must not repeat: an InputError "where: ... (first on line L)" if it does.
void check_unique_key(std::map<std::string, std::size_t>& lines, const std::string& key, std::size_t line,
                      const std::string& where);

/// The rows by their key.
template <typename Row>
std::map<std::string, const Row*> by_key(const std::vector<Row>& rows) {
  std::map<std::string, const Row*> map;
  for (const Row& r : rows) map[r.key] = &r;
  return map;
}

}  // namespace dcmstress::check
