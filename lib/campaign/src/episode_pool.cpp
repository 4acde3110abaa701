#include "dcmstress/campaign/episode_pool.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <thread>

#include "dcmstress/campaign/campaign_plan.hpp"
#include "dcmstress/campaign/episode.hpp"

namespace dcmstress::campaign {

std::optional<std::size_t> EpisodeQueue::next() {
  const std::lock_guard lock(mutex_);
  if (next_ >= indices_.size()) return std::nullopt;
  return indices_[next_++];
}

void EpisodeQueue::close() {
  const std::lock_guard lock(mutex_);
  next_ = indices_.size();
}

EpisodeRecord run_campaign_episode(const RobotAssets& robot, const CampaignSpec& spec, std::size_t index,
                                   const std::optional<std::size_t>& inject_failure) {
  const std::size_t strategy = index % spec.strategies.size();
  std::vector<double> values = case_values(spec, index / spec.strategies.size());
  try {
    if (inject_failure == index) throw std::runtime_error("injected failure (test hook)");
    const EpisodeResult result = run_episode(robot, episode_spec(spec, strategy, values));
    return make_record(index, strategy, std::move(values), result);
  } catch (const std::exception& e) {
    return error_record(index, strategy, std::move(values), e.what());
  }
}

void run_episode_pool(const RobotAssets& robot, const CampaignSpec& spec, EpisodeSource& source, EpisodeSink& sink,
                      const PoolOptions& options) {
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto worker = [&] {
    try {
      while (!failed && !(options.stop && options.stop->load())) {
        const std::optional<std::size_t> index = source.next();
        if (!index) return;
        sink.finished(run_campaign_episode(robot, spec, *index, options.inject_failure));
      }
    } catch (...) {
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      failed = true;
    }
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < std::max(1u, options.threads); ++t) pool.emplace_back(worker);
    worker();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace dcmstress::campaign
