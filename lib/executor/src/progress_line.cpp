#include "dcmstress/executor/progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace dcmstress::executor {

std::string duration_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  return buffer;
}

ProgressLine::ProgressLine(std::string command, std::string unit, bool quiet)
    : command_(std::move(command)), unit_(std::move(unit)), quiet_(quiet), tty_(isatty(STDERR_FILENO)) {}

ProgressLine::~ProgressLine() {
  if (line_open_) std::fputc('\n', stderr);
}

void ProgressLine::finished(std::size_t done, std::size_t total, const std::string& suffix) {
  ++finished_;
  const auto now = Clock::now();
  const auto interval = tty_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  if (quiet_ || (now - last_print_ < interval && done != total)) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(finished_) / elapsed : 0.0;
  char counts[160];
  std::snprintf(counts, sizeof counts, "%s: %zu/%zu %s, %.2f %s/s, ETA %s", command_.c_str(), done, total,
                unit_.c_str(), rate, unit_.c_str(),
                rate > 0.0 ? duration_text(static_cast<double>(total - done) / rate).c_str() : "-");
  const std::string line = counts + suffix;
  if (tty_) {
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    line_open_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace dcmstress::executor
