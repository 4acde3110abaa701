#pragma once
/// @file
/// Progress of `dcmstress max-push` on stderr: on a terminal one line redrawn
/// at most five times a second, else a plain line every 10 s: searches
/// done/total, searches per second since this run started, and the ETA.

#include <chrono>
#include <cstddef>

#include "dcmstress/campaign/max_push_runner.hpp"

namespace dcmstress::app {

class MaxPushProgress : public campaign::MaxPushObserver {
 public:
  explicit MaxPushProgress(bool quiet);
  ~MaxPushProgress() override;
  void on_search(const campaign::SearchRow& row, std::size_t done, std::size_t total) override;

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_, tty_;
  Clock::time_point start_ = Clock::now(), last_print_ = Clock::now();
  std::size_t finished_ = 0;  ///< by this run
  bool line_open_ = false;
};

}  // namespace dcmstress::app
