#pragma once
/// @file
/// Ctrl-C (SIGINT), SIGTERM and SIGUSR2 for a long command, without a
/// global flag: while a SignalWatcher lives, these signals are blocked in
/// this thread and in every thread it starts, and one watcher thread waits
/// for them with sigwait() and raises stop(). Construct it before starting
/// worker threads (and before MPI_Init, whose threads inherit the mask).
/// SIGUSR2 is for MPI runs: OpenMPI's mpirun forwards it to every rank at
/// once, while on SIGINT or SIGTERM it signals the ranks only a second
/// later and kills them a second after that.

#include <atomic>
#include <csignal>
#include <functional>
#include <thread>

namespace dcmstress::executor {

class SignalWatcher {
 public:
  /// `on_signal` runs on the watcher thread when the first signal arrives.
  explicit SignalWatcher(std::function<void()> on_signal);
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

  const std::atomic<bool>& stop() const { return stop_; }

 private:
  sigset_t waited_{};
  sigset_t previous_{};
  std::atomic<bool> stop_{false};
  std::thread watcher_;
};

}  // namespace dcmstress::executor
