#include "dcmstress/sim/simulation_check.hpp"

#include <stdexcept>

#include "dcmstress/input_error.hpp"
#include "dcmstress/sim/simulator.hpp"

namespace dcmstress::sim {

void check_simulation(const urdf::ModelInterface& urdf, const SimConfig& config, const Eigen::VectorXd& q0,
                      const std::string& where) {
  for (const EngineKind engine : {EngineKind::kBullet, EngineKind::kMujoco}) {
    const std::string prefix = where + ": " + std::string(engine_name(engine)) + ": ";
    SimConfig on_engine = config;
    on_engine.engine = engine;
    try {
      Simulator simulator(urdf, on_engine);
      simulator.reset(q0, Eigen::VectorXd::Zero(q0.size() - 1));
    } catch (const std::runtime_error& e) {  // InputError, and MuJoCo's compiler errors
      throw InputError(prefix + e.what());
    } catch (const std::invalid_argument& e) {  // a q0 of the wrong size
      throw InputError(prefix + e.what());
    }
  }
}

}  // namespace dcmstress::sim
