/// @file
/// `dcmstress plan`: the planned DCM and VRP reference of a footstep file, as CSV.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "dcmstress/dcm/reference_generator.hpp"
#include "dcmstress/episode/footstep_csv.hpp"
#include "dcmstress/input_error.hpp"
#include "gait_options.hpp"

namespace dcmstress::app {

namespace {

/// Longest output accepted, in samples.
constexpr double kMaxSamples = 1e7;

struct PlanOptions {
  GaitOptions gait;
  double dt = 0.01;  ///< s
};

void run_plan(const PlanOptions& options) {
  const dcm::Timing timing = checked_timing(options.gait);
  require_positive("--dt", options.dt, "s");
  const dcm::FootstepPlan plan = episode::read_footstep_csv(options.gait.footsteps);
  dcm::ReferenceGenerator generator(timing, plan.size());
  generator.update(plan);

  const double samples = std::floor(generator.duration() / options.dt + 1e-9) + 1.0;
  if (samples > kMaxSamples) {
    throw InputError("--dt: " + std::to_string(options.dt) + " s gives " + std::to_string(samples) +
                     " samples; at most 10000000 are allowed");
  }
  std::string out = "t,phase,step,xi_x,xi_y,xi_z,v_x,v_y,v_z\n";
  char line[256];
  for (long k = 0; k < static_cast<long>(samples); ++k) {
    const double t = static_cast<double>(k) * options.dt;
    const dcm::Phase phase = generator.phase(t);
    const dcm::DcmReference ref = generator.evaluate(phase);
    std::snprintf(line, sizeof line, "%.9g,%s,%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", t,
                  phase.support == dcm::Support::Single ? "SS" : "DS", phase.step, ref.xi_W.x(), ref.xi_W.y(),
                  ref.xi_W.z(), ref.v_W.x(), ref.v_W.y(), ref.v_W.z());
    out += line;
  }
  std::cout << out;
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* cmd = add_command(app, "plan", "Print the planned DCM and VRP reference of a footstep file as CSV",
                              "Print the planned DCM and VRP reference of a footstep file as CSV "
                              "(t,phase,step,xi_x,xi_y,xi_z,v_x,v_y,v_z), from t = 0 to the start of the rest. "
                              "Step 0 is the initial double support; step i >= 1 is the single support on footstep i "
                              "(line i+2 of the file, after the header) and the double support after it.");
  add_gait_options(*cmd, options->gait);
  cmd->add_option("--dt", options->dt, "sample period, s (> 0)")->capture_default_str();
  cmd->callback([options] { run_plan(*options); });
}

}  // namespace dcmstress::app
