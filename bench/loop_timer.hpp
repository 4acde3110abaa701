#pragma once
/// @file
/// Benchmark helper: the wall and thread-CPU time of one timed loop of
/// simulation, reported as Google Benchmark counters per simulated ms (the
/// CPU figure is the steadier one on a shared machine).

#include <benchmark/benchmark.h>

#include <time.h>

#include <chrono>

namespace dcmstress::bench {

inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

class LoopTimer {
 public:
  LoopTimer() : wall0_(std::chrono::steady_clock::now()), cpu0_(thread_cpu_seconds()) {}

  /// Sets the iteration's (manual) time to the wall time since construction
  /// and the counters sim_ms_per_wall_ms, sim_ms_per_cpu_ms and
  /// cpu_us_per_sim_ms for `simulated_s` seconds simulated.
  void report(benchmark::State& state, double simulated_s) const {
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
    const double cpu_s = thread_cpu_seconds() - cpu0_;
    state.SetIterationTime(wall_s);
    state.counters["sim_ms_per_wall_ms"] = simulated_s / wall_s;
    state.counters["sim_ms_per_cpu_ms"] = simulated_s / cpu_s;
    state.counters["cpu_us_per_sim_ms"] = 1e3 * cpu_s / simulated_s;
  }

 private:
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_;
};

}  // namespace dcmstress::bench
