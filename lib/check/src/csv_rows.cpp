#include "csv_rows.hpp"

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

}  // namespace dcmstress::check
