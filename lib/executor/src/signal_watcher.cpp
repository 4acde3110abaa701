#include "dcmstress/executor/signal_watcher.hpp"

#include <pthread.h>

namespace dcmstress::executor {

SignalWatcher::SignalWatcher(std::function<void()> on_signal) {
  sigemptyset(&waited_);
  sigaddset(&waited_, SIGINT);
  sigaddset(&waited_, SIGTERM);
  sigaddset(&waited_, SIGUSR2);
  sigaddset(&waited_, SIGUSR1);  // sent by the destructor to end the watcher
  pthread_sigmask(SIG_BLOCK, &waited_, &previous_);
  watcher_ = std::thread([this, on_signal = std::move(on_signal)] {
    int signal = 0;
    sigwait(&waited_, &signal);
    if (signal == SIGUSR1) return;
    stop_ = true;
    on_signal();
  });
}

SignalWatcher::~SignalWatcher() {
  if (!stop_) pthread_kill(watcher_.native_handle(), SIGUSR1);
  watcher_.join();
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

}  // namespace dcmstress::executor
