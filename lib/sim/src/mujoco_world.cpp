#include "mujoco_world.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

#include "mujoco_model.hpp"

namespace dcmstress::sim {
namespace {

void write_heights(mjModel& m, const HeightField& h) {
  const int id = mj_name2id(&m, mjOBJ_HFIELD, "terrain");
  if (id < 0 || m.hfield_nrow[id] != h.ny || m.hfield_ncol[id] != h.nx) {
    throw std::logic_error("apply_mujoco_world: the model has no height field of the world's size");
  }
  const auto [low, high] = std::minmax_element(h.heights.begin(), h.heights.end());
  const double elevation = std::max(*high - *low, kMujocoHeightFieldElevationMin);
  float* data = m.hfield_data + m.hfield_adr[id];
  // Both index vertex (i, j) as j nx + i, i along x (MuJoCo's column).
  for (std::size_t k = 0; k < h.heights.size(); ++k) data[k] = static_cast<float>((h.heights[k] - *low) / elevation);
}

/// At rest a contact's force is aref / R with aref = K_int d depth, R = (1 - d) w / d and, in the
/// direct form solref = (-s, -beta), K_int = s / d^2 and B_int = beta / d (w: the body's
/// translational inverse weight body_invweight0). So one corner's stiffness is s / ((1 - d) w)
/// and, in the soft limit, its damping beta / ((1 - d) w).
void write_compliance(mjModel& m, const Compliance& c) {
  const double d = kMujocoCompliantImpedance;
  const double k_corner = c.stiffness / 4.0;
  const double b_corner = c.damping / 4.0;
  for (int g = 0; g < m.ngeom; ++g) {
    const int body = m.geom_bodyid[g];
    if (body == 0) continue;
    const double w = m.body_invweight0[2 * body];
    m.geom_solref[mjNREF * g] = -k_corner * (1.0 - d) * w;
    m.geom_solref[mjNREF * g + 1] = -b_corner * (1.0 - d) * w;
    const double solimp[5] = {d, d, 0.001, 0.5, 2.0};
    std::copy(solimp, solimp + 5, m.geom_solimp + mjNIMP * g);
  }
}

}  // namespace

void apply_mujoco_world(mjModel& m, const World& world) {
  if (world.height_field) write_heights(m, *world.height_field);
  if (world.compliance) write_compliance(m, *world.compliance);
}

std::vector<bool> mujoco_obstacle_geoms(const mjModel& m, const World& world) {
  std::vector<bool> obstacle(m.ngeom, false);
  for (std::size_t k = 0; k < world.boxes.size(); ++k) {
    if (!world.boxes[k].obstacle) continue;
    const int g = mj_name2id(&m, mjOBJ_GEOM, ("world_box" + std::to_string(k)).c_str());
    if (g < 0) throw std::logic_error("mujoco_obstacle_geoms: the model lacks world_box" + std::to_string(k));
    obstacle[g] = true;
  }
  return obstacle;
}

}  // namespace dcmstress::sim
