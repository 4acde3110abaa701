#pragma once
// Test helpers: URDF files of the lib/sim test robots (paths relative to the
// source root, ctest's working directory); TORO's is test::toro_urdf()
// (tests/support).

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <urdf_parser/urdf_parser.h>

#include "dcmstress/input_error.hpp"
#include "dcmstress/sim/sim_config.hpp"

namespace dcmstress::sim::test {

/// The whole-body engines the simulator tests run on: each test case takes
/// `GENERATE(from_range(kWholeBodyEngines))` and runs once per engine.
inline const std::vector<EngineKind> kWholeBodyEngines = {EngineKind::kBullet, EngineKind::kMujoco};

/// The default configuration on `engine`.
inline SimConfig on_engine(EngineKind engine) {
  SimConfig config;
  config.engine = engine;
  return config;
}

inline constexpr const char* kMiniBiped = "tests/sim/data/mini_biped.urdf";
inline constexpr const char* kSled = "tests/sim/data/sled.urdf";
inline constexpr const char* kBlock = "tests/sim/data/block.urdf";

inline urdf::ModelInterfaceSharedPtr load_urdf(const std::filesystem::path& path) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path.string());
  REQUIRE(model);
  return model;
}

inline urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  REQUIRE(model);
  return model;
}

/// Identity base orientation at `p_W_base`, all joints and velocities zero.
inline Eigen::VectorXd standing_q(int num_joints, const Eigen::Vector3d& p_W_base) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7 + num_joints);
  q.head<3>() = p_W_base;
  q[6] = 1.0;
  return q;
}

/// The message of the InputError that `f` throws, or a note that it threw none.
template <class F>
std::string input_error_message(F&& f) {
  try {
    f();
  } catch (const dcmstress::InputError& e) {
    return e.what();
  }
  return "(no InputError thrown)";
}

}  // namespace dcmstress::sim::test

namespace Catch {
template <>
struct StringMaker<dcmstress::sim::EngineKind> {
  static std::string convert(dcmstress::sim::EngineKind kind) { return std::string(dcmstress::sim::engine_name(kind)); }
};
}  // namespace Catch
