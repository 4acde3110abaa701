// TORO of the tests from robots/toro, through lib/robot's robot folder
// reader: the one place that test code calls it (toro.hpp).

#include "dcmstress/test/toro.hpp"

#include <map>
#include <memory>
#include <string>

#include "dcmstress/robot/robot_model.hpp"

namespace dcmstress::test {
namespace {

/// One T per source root, built by load(folder) on first use.
template <class T, class Load>
const T& once_per_root(const std::filesystem::path& source_root, Load load) {
  static std::map<std::string, std::unique_ptr<const T>> cache;
  std::unique_ptr<const T>& entry = cache[source_root.lexically_normal().string()];
  if (!entry) entry = std::make_unique<const T>(load(toro_folder(source_root)));
  return *entry;
}

}  // namespace

std::filesystem::path toro_folder(const std::filesystem::path& source_root) {
  return (source_root / "robots/toro").lexically_normal();
}

const RobotConfig& toro_config(const std::filesystem::path& source_root) {
  return once_per_root<RobotConfig>(source_root, [](const std::filesystem::path& folder) {
    return robot::load_robot_config(folder);
  });
}

std::filesystem::path toro_urdf(const std::filesystem::path& source_root) { return toro_config(source_root).urdf; }

model::Model load_toro_model(const std::filesystem::path& source_root) {
  return robot::build_robot_model(toro_config(source_root));
}

model::StanceSpec toro_stance_spec(const model::Model& model, const std::filesystem::path& source_root) {
  return robot::stance_spec(model, toro_config(source_root));
}

Eigen::VectorXd toro_nominal_stance(const model::Model& model, const std::filesystem::path& source_root) {
  return robot::robot_nominal_stance(model, toro_config(source_root));
}

const RobotAssets& toro_assets(const std::filesystem::path& source_root) {
  return once_per_root<RobotAssets>(source_root, [](const std::filesystem::path& folder) {
    return robot::load_robot_assets(folder);
  });
}

control::ControllerConfig toro_controller_config(double t_ss, double t_ds, const control::Strategy& strategy,
                                                 const std::filesystem::path& source_root) {
  return robot::controller_config(toro_config(source_root), t_ss, t_ds, strategy);
}

}  // namespace dcmstress::test
