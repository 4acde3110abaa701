#pragma once
/// @file
/// Progress of a long command on stderr: on a terminal one line redrawn at
/// most five times a second, else a plain line every 10 s: done/total, the
/// rate since this run started, the ETA, and what the command adds.

#include <chrono>
#include <cstddef>
#include <string>

namespace dcmstress::executor {

/// "1m05s", or "2h03m" from an hour on.
std::string duration_text(double seconds);

class ProgressLine {
 public:
  /// `command` starts the line ("dcmstress run"), `unit` names what is
  /// counted ("episodes"); `quiet` prints nothing.
  ProgressLine(std::string command, std::string unit, bool quiet);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Counts one more finished task of this run and prints, if it is time (always at done == total),
  /// "<command>: done/total <unit>, <rate> <unit>/s, ETA <time><suffix>".
  void finished(std::size_t done, std::size_t total, const std::string& suffix = {});

 private:
  using Clock = std::chrono::steady_clock;
  std::string command_, unit_;
  bool quiet_, tty_;
  Clock::time_point start_ = Clock::now(), last_print_ = Clock::now();
  std::size_t finished_ = 0;  ///< by this run
  bool line_open_ = false;
};

}  // namespace dcmstress::executor
