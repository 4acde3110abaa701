#include "csv_rows.hpp"

#include <sstream>

#include "dcmstress/io/text_file.hpp"

namespace dcmstress::check {

std::vector<std::string> read_lines(const std::filesystem::path& file) {
  std::istringstream in(io::read_text_file(file));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace dcmstress::check
