#include "dcmstress/sim/world.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "dcmstress/input_error.hpp"

namespace dcmstress::sim {
namespace {

std::string number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

/// Throws unless lower <= x <= upper (or lower < x with open_lower), naming the field.
void require_in(double x, double lower, double upper, bool open_lower, const std::string& field,
                const std::string& unit) {
  const bool ok = std::isfinite(x) && (open_lower ? x > lower : x >= lower) && x <= upper;
  if (ok) return;
  throw InputError(field + ": " + number(x) + " is out of range (allowed: " + (open_lower ? "(" : "[") + number(lower) +
                   ", " + number(upper) + "]" + (unit.empty() ? "" : " " + unit) + ")");
}

void validate_box(const WorldBox& box, std::size_t k) {
  const std::string field = "World.boxes[" + std::to_string(k) + "]";
  for (int i = 0; i < 3; ++i) {
    require_in(box.half_size[i], 0.0, 100.0, true, field + ".half_size", "m");
    require_in(box.X_W_box.translation()[i], -1000.0, 1000.0, false, field + ".X_W_box (centre)", "m");
  }
  const Eigen::Matrix3d R = box.X_W_box.linear();
  if (!((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9 && R.determinant() > 0.0)) {
    throw InputError(field + ".X_W_box: its rotation is not a rotation matrix (allowed: orthonormal, det +1)");
  }
}

void validate_height_field(const HeightField& h) {
  require_in(h.cell, 0.0, 10.0, true, "World.height_field.cell", "m");
  require_in(h.nx, 2, 1e6, false, "World.height_field.nx", "vertices");
  require_in(h.ny, 2, 1e6, false, "World.height_field.ny", "vertices");
  require_in(static_cast<double>(h.nx) * h.ny, 4, 1e6, false, "World.height_field.nx * ny", "vertices");
  for (int i = 0; i < 2; ++i) require_in(h.p_W_center[i], -1000.0, 1000.0, false, "World.height_field.p_W_center", "m");
  const std::size_t n = static_cast<std::size_t>(h.nx) * static_cast<std::size_t>(h.ny);
  if (h.heights.size() != n) {
    throw InputError("World.height_field.heights: " + std::to_string(h.heights.size()) +
                     " heights (allowed: nx * ny = " + std::to_string(n) + ")");
  }
  for (std::size_t k = 0; k < n; ++k) {
    require_in(h.heights[k], -10.0, 10.0, false, "World.height_field.heights[" + std::to_string(k) + "]", "m");
  }
}

}  // namespace

bool World::is_default() const { return base_height == 0.0 && boxes.empty() && !height_field && !compliance; }

bool BodyError::is_default() const { return mass_scale == 1.0 && payload_mass == 0.0; }

void validate(const World& world) {
  require_in(world.base_height, -10.0, 10.0, false, "World.base_height", "m");
  for (std::size_t k = 0; k < world.boxes.size(); ++k) validate_box(world.boxes[k], k);
  if (world.height_field) validate_height_field(*world.height_field);
  if (world.compliance) {
    require_in(world.compliance->stiffness, 0.0, 1e9, true, "World.compliance.stiffness", "N/m");
    require_in(world.compliance->damping, kMinCompliantDamping, 1e7, false, "World.compliance.damping", "N s/m");
  }
}

void validate(const BodyError& error) {
  require_in(error.mass_scale, 0.0, 10.0, true, "BodyError.mass_scale", "");
  require_in(error.payload_mass, 0.0, 1000.0, false, "BodyError.payload_mass", "kg");
  if (error.payload_mass == 0.0) return;
  require_in(error.p_link_payload.norm(), 0.0, 2.0, false, "BodyError.p_link_payload (distance from the link origin)",
             "m");
}

}  // namespace dcmstress::sim
