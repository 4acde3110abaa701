#include "dcmstress/episode/footstep_csv.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"
#include "dcmstress/io/input_limits.hpp"
#include "dcmstress/io/text_file.hpp"

namespace dcmstress::episode {

namespace {

constexpr std::string_view kHeader = "side,x,y,yaw_deg";

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && space(s.front())) {
    s.remove_prefix(1);
  }
  while (!s.empty() && space(s.back())) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) {
      return cells;
    }
    start = comma + 1;
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

class LineError {
 public:
  LineError(const std::string& source, std::size_t line) : where_(source + ":" + std::to_string(line) + ": ") {}
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_ + what); }

 private:
  std::string where_;
};

double parse_number(std::string_view cell, const char* column, const LineError& at) {
  const std::optional<double> value = io::parse_number<double>(cell);
  if (!value || !std::isfinite(*value)) {
    at.fail(std::string("column ") + column + ": '" + std::string(cell) + "' is not a finite number");
  }
  return *value;
}

dcm::Side parse_side(std::string_view cell, const LineError& at) {
  const std::string s = lower(cell);
  if (s == "l" || s == "left") {
    return dcm::Side::Left;
  }
  if (s == "r" || s == "right") {
    return dcm::Side::Right;
  }
  at.fail("column side: '" + std::string(cell) + "' is not a side; allowed L, R, left, right");
}

const char* side_name(dcm::Side side) { return side == dcm::Side::Left ? "left" : "right"; }

}  // namespace

dcm::FootstepPlan parse_footstep_csv(std::istream& in, const std::string& source) {
  std::vector<dcm::Footstep> steps;
  std::string line;
  std::size_t number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++number;
    std::string_view text = trim(line);
    if (number == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") {
      text = trim(text.substr(3));
    }
    const LineError at(source, number);
    if (!header_seen) {
      std::string compact;
      for (const auto cell : split_cells(text)) {
        if (!compact.empty()) {
          compact.push_back(',');
        }
        compact.append(lower(cell));
      }
      if (compact != kHeader) {
        at.fail("the header is '" + std::string(text) + "'; expected '" + std::string(kHeader) + "'");
      }
      header_seen = true;
      continue;
    }
    if (text.empty()) {
      continue;
    }
    const auto cells = split_cells(text);
    if (cells.size() != 4) {
      at.fail(std::to_string(cells.size()) + " cells; expected 4 (" + std::string(kHeader) + ")");
    }
    dcm::Footstep f;
    f.side = parse_side(cells[0], at);
    const double x = parse_number(cells[1], "x", at);
    const double y = parse_number(cells[2], "y", at);
    const double yaw_deg = parse_number(cells[3], "yaw_deg", at);
    f.p_W = Eigen::Vector3d(x, y, 0.0);
    f.yaw = yaw_deg * std::numbers::pi / 180.0;
    if (!steps.empty() && steps.back().side == f.side) {
      at.fail(std::string("side ") + side_name(f.side) +
              " repeats the side of the previous footstep; sides must alternate");
    }
    steps.push_back(f);
  }
  if (!header_seen) {
    throw InputError(source + ": the file is empty; expected the header '" + std::string(kHeader) + "'");
  }
  if (steps.size() < 3) {
    throw InputError(source + ": " + std::to_string(steps.size()) +
                     " footsteps; at least 3 are needed (the foot that swings first, the first stance foot, "
                     "one landing)");
  }
  dcm::FootstepPlan plan(steps.size());
  for (const auto& f : steps) {
    plan.push_back(f);
  }
  return plan;
}

dcm::FootstepPlan read_footstep_csv(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(file.string() + ": is a directory, not a footstep file");
  }
  const std::string text = io::read_text_file(file, io::kCsvLimits.max_bytes);
  io::check_size_and_lines(text, file, io::kCsvLimits);
  std::istringstream in(text);
  return parse_footstep_csv(in, file.string());
}

}  // namespace dcmstress::episode
