#include "campaign_progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

#include "dcmstress/control/strategy.hpp"

namespace dcmstress::app {
namespace {

std::string duration_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  return buffer;
}

}  // namespace

CampaignProgress::CampaignProgress(const campaign::CampaignSpec& spec, bool quiet)
    : spec_(spec), quiet_(quiet), tty_(isatty(STDERR_FILENO)), n_(spec.strategies.size()), recovered_(spec.strategies.size()) {}

CampaignProgress::~CampaignProgress() {
  if (line_open_) std::fputc('\n', stderr);
}

void CampaignProgress::on_episode(const campaign::EpisodeRecord& record, std::size_t done, std::size_t total) {
  ++ran_;
  if (record.outcome != campaign::Outcome::Error) {
    ++n_[record.strategy];
    if (record.outcome == campaign::Outcome::Recovered) ++recovered_[record.strategy];
  }
  const auto now = Clock::now();
  const auto interval = tty_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  if (quiet_ || (now - last_print_ < interval && done != total)) return;
  last_print_ = now;
  print(done, total);
}

void CampaignProgress::print(std::size_t done, std::size_t total) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(ran_) / elapsed : 0.0;
  std::string line = "dcmstress run: " + std::to_string(done) + "/" + std::to_string(total);
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, ", %.2f episodes/s, ETA %s", rate,
                rate > 0.0 ? duration_text(static_cast<double>(total - done) / rate).c_str() : "-");
  line += buffer;
  for (std::size_t s = 0; s < n_.size(); ++s) {
    std::snprintf(buffer, sizeof buffer, " | %s %.0f %%", control::strategy_name(spec_.strategies[s]).c_str(),
                  n_[s] ? 100.0 * static_cast<double>(recovered_[s]) / static_cast<double>(n_[s]) : 0.0);
    line += buffer;
  }
  if (tty_) {
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    line_open_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace dcmstress::app
