#include "dcmstress/io/input_limits.hpp"

#include <algorithm>
#include <string>

#include "dcmstress/input_error.hpp"

namespace dcmstress::io {

void check_size_and_lines(std::string_view text, const std::filesystem::path& file, const InputLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw InputError(file.string() + ": " + std::to_string(text.size()) + " bytes is too large (allowed: at most " +
                     std::to_string(limits.max_bytes) + " bytes)");
  std::size_t line = 1;
  for (std::size_t start = 0; start <= text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    if (end - start > limits.max_line_length)
      throw InputError(file.string() + ":" + std::to_string(line) + ": the line has " + std::to_string(end - start) +
                       " characters (allowed: at most " + std::to_string(limits.max_line_length) + ")");
    start = end + 1;
  }
}

}  // namespace dcmstress::io
