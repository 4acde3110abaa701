// The signal watcher: SIGUSR2 (as mpirun forwards it) sets stop() and runs
// the callback once, on the watcher thread; while the watcher lives SIGINT,
// SIGTERM and SIGUSR2 are blocked in this thread; destroying a watcher that
// saw no signal returns promptly, and either way the signal mask is
// restored, so a later signal reaches the handler installed before.

#include <catch2/catch.hpp>

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "dcmstress/executor/signal_watcher.hpp"

using dcmstress::executor::SignalWatcher;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<int> handled{0};  // SIGUSR2s that reached the handler instead of a watcher

extern "C" void count_signal(int) { handled.fetch_add(1); }

/// While it lives, SIGUSR2 runs count_signal instead of ending the process.
class CountingHandler {
 public:
  CountingHandler() {
    struct sigaction action {};
    action.sa_handler = count_signal;
    sigemptyset(&action.sa_mask);
    REQUIRE(::sigaction(SIGUSR2, &action, &previous_) == 0);
    handled = 0;
  }
  ~CountingHandler() { ::sigaction(SIGUSR2, &previous_, nullptr); }
  CountingHandler(const CountingHandler&) = delete;
  CountingHandler& operator=(const CountingHandler&) = delete;

 private:
  struct sigaction previous_ {};
};

bool blocked(int signal) {
  sigset_t mask;
  sigemptyset(&mask);
  pthread_sigmask(SIG_BLOCK, nullptr, &mask);
  return sigismember(&mask, signal) == 1;
}

/// Waits up to 5 s for `flag`.
bool wait_for(const std::atomic<bool>& flag) {
  const auto end = Clock::now() + std::chrono::seconds(5);
  while (!flag && Clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return flag;
}

}  // namespace

TEST_CASE("SIGUSR2 sets stop() and runs the callback once, on the watcher thread", "[signal_watcher]") {
  const CountingHandler handler;
  REQUIRE_FALSE(blocked(SIGUSR2));
  std::atomic<int> calls{0};
  std::thread::id caller;
  {
    SignalWatcher watcher([&] {
      caller = std::this_thread::get_id();
      ++calls;
    });
    CHECK(blocked(SIGINT));
    CHECK(blocked(SIGTERM));
    CHECK(blocked(SIGUSR2));
    CHECK_FALSE(watcher.stop());
    REQUIRE(::kill(::getpid(), SIGUSR2) == 0);
    REQUIRE(wait_for(watcher.stop()));
    ::kill(::getpid(), SIGUSR2);  // a second one: no second callback
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    CHECK(calls == 1);
    CHECK(handled == 0);  // blocked here while the watcher lives
  }
  CHECK(calls == 1);
  CHECK(caller != std::this_thread::get_id());
  CHECK_FALSE(blocked(SIGUSR2));
  CHECK_FALSE(blocked(SIGINT));
  // The second signal was pending; with the mask restored it reached the handler.
  CHECK(handled == 1);
}

TEST_CASE("a signal sent from a worker thread reaches the watcher too", "[signal_watcher]") {
  const CountingHandler handler;
  std::atomic<int> calls{0};
  {
    SignalWatcher watcher([&] { ++calls; });
    // The worker inherits the blocked mask; kill() signals the process, as Ctrl-C and mpirun do
    // (a raise() in the worker would be pending on the worker alone, where no sigwait() sees it).
    std::thread worker([] { ::kill(::getpid(), SIGUSR2); });
    worker.join();
    REQUIRE(wait_for(watcher.stop()));
  }
  CHECK(calls == 1);
  CHECK(handled == 0);
}

TEST_CASE("destroying a watcher that saw no signal returns promptly and restores the mask", "[signal_watcher]") {
  const CountingHandler handler;
  REQUIRE_FALSE(blocked(SIGUSR2));
  int calls = 0;
  const auto start = Clock::now();
  {
    const SignalWatcher watcher([&] { ++calls; });
    CHECK(blocked(SIGUSR2));
    CHECK_FALSE(watcher.stop());
  }
  CHECK(Clock::now() - start < std::chrono::milliseconds(500));
  CHECK(calls == 0);
  CHECK_FALSE(blocked(SIGUSR2));
  CHECK_FALSE(blocked(SIGINT));
  CHECK_FALSE(blocked(SIGTERM));
  CHECK_FALSE(blocked(SIGUSR1));  // the destructor's own wake-up signal is not left blocked either
  ::raise(SIGUSR2);
  CHECK(handled == 1);  // the signal goes to the handler again, no watcher waits for it
}
