#include "csv_rows.hpp"

#include <cmath>
#include <sstream>

#include "dcmstress/io/input_limits.hpp"
#include "dcmstress/io/text_file.hpp"

namespace dcmstress::check {

std::vector<std::string> read_lines(const std::filesystem::path& file) {
  const std::string text = io::read_text_file(file, io::kCsvLimits.max_bytes);
  io::check_size_and_lines(text, file, io::kCsvLimits);
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

double field_in_range(std::string_view text, const std::string& where, std::string_view column, double lower,
                      double upper) {
  const std::optional<double> value = io::parse_number<double>(text);
  if (!value || !std::isfinite(*value) || *value < lower || *value > upper) {
    std::ostringstream what;
    what << where << ": " << column << ": '" << text << "' is not a number in [" << lower << ", " << upper << "]";
    throw InputError(what.str());
  }
  return *value;
}

void check_unique_key(std::map<std::string, std::size_t>& lines, const std::string& key, std::size_t line,
                      const std::string& where) {
  const auto [first, inserted] = lines.emplace(key, line);
  if (!inserted)
    throw InputError(where + ": the row " + key + " repeats the row on line " + std::to_string(first->second) +
                     " (each bin or row once)");
}

}  // namespace dcmstress::check
