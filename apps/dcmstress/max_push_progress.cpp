#include "max_push_progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace dcmstress::app {

MaxPushProgress::MaxPushProgress(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO)) {}

MaxPushProgress::~MaxPushProgress() {
  if (line_open_) std::fputc('\n', stderr);
}

void MaxPushProgress::on_search(const campaign::SearchRow&, std::size_t done, std::size_t total) {
  ++finished_;
  const auto now = Clock::now();
  const auto interval = tty_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  if (quiet_ || (now - last_print_ < interval && done != total)) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(finished_) / elapsed : 0.0;
  char line[160];
  if (rate > 0.0)
    std::snprintf(line, sizeof line, "dcmstress max-push: %zu/%zu searches, %.3f searches/s, ETA %.0f s", done, total, rate,
                  static_cast<double>(total - done) / rate);
  else
    std::snprintf(line, sizeof line, "dcmstress max-push: %zu/%zu searches", done, total);
  if (tty_) {
    std::fprintf(stderr, "\r%s\033[K", line);
    line_open_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

}  // namespace dcmstress::app
