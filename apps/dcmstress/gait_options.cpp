#include "gait_options.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "dcmstress/input_error.hpp"

namespace dcmstress::app {

namespace {

bool parse_number(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return !text.empty() && ec == std::errc() && ptr == end && std::isfinite(value);
}

}  // namespace

void add_gait_options(CLI::App& cmd, GaitOptions& options) {
  cmd.add_option("--footsteps", options.footsteps, "footstep CSV file: header side,x,y,yaw_deg")->required();
  cmd.add_option("--t-ss", options.t_ss, "single support duration, s (> 0)")->required();
  cmd.add_option("--t-ds", options.t_ds, "double support duration, s (> 0)")->required();
  cmd.add_option("--dz", options.dz, "average CoM height above the ground, m (> 0)")->required();
}

void require_positive(const char* option, double value, const char* unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream msg;
    msg << option << ": " << value << " is not allowed; expected a finite value > 0 " << unit;
    throw InputError(msg.str());
  }
}

dcm::Timing checked_timing(const GaitOptions& options) {
  require_positive("--t-ss", options.t_ss, "s");
  require_positive("--t-ds", options.t_ds, "s");
  require_positive("--dz", options.dz, "m");
  return dcm::Timing{options.t_ss, options.t_ds, options.dz};
}

Eigen::Vector2d parse_pair(const char* option, const std::string& text) {
  const std::size_t comma = text.find(',');
  Eigen::Vector2d out;
  if (comma == std::string::npos || !parse_number(text.substr(0, comma), out.x()) ||
      !parse_number(text.substr(comma + 1), out.y())) {
    throw InputError(std::string(option) + ": '" + text + "' is not two finite numbers A,B");
  }
  return out;
}

}  // namespace dcmstress::app
