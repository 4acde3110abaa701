#pragma once
/// @file
/// Progress of `dcmstress max-push` on stderr (executor/progress_line.hpp):
/// searches done/total, searches per second since this run started, the ETA.

#include <cstddef>

#include "dcmstress/executor/progress_line.hpp"
#include "dcmstress/maxpush/max_push_runner.hpp"

namespace dcmstress::maxpush {

class MaxPushProgress final : public MaxPushObserver {
 public:
  explicit MaxPushProgress(bool quiet) : line_("dcmstress max-push", "searches", quiet) {}
  void on_result(const SearchRow&, std::size_t done, std::size_t total) override { line_.finished(done, total); }

 private:
  executor::ProgressLine line_;
};

}  // namespace dcmstress::maxpush
