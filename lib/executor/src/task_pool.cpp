#include "dcmstress/executor/task_pool.hpp"

#include <algorithm>
#include <exception>
#include <thread>

namespace dcmstress::executor {

std::optional<std::size_t> TaskQueue::next() {
  const std::lock_guard lock(mutex_);
  if (next_ >= indices_.size()) return std::nullopt;
  return indices_[next_++];
}

void TaskQueue::close() {
  const std::lock_guard lock(mutex_);
  next_ = indices_.size();
}

void run_task_pool(TaskSource& source, const TaskFactory& make_task, const PoolOptions& options) {
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto worker = [&] {
    try {
      const Task task = make_task();
      while (!failed && !(options.stop && options.stop->load())) {
        const std::optional<std::size_t> index = source.next();
        if (!index) return;
        task(*index);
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

void run_task_pool(TaskSource& source, const Task& task, const PoolOptions& options) {
  run_task_pool(
      source, [&task]() -> Task { return task; }, options);
}

void run_row_pool(TaskSource& source, const RowTaskFactory& make_task, RowSink& sink, const PoolOptions& options) {
  run_task_pool(
      source, [&]() -> Task { return [task = make_task(), &sink](std::size_t index) { sink.finished(task(index)); }; },
      options);
}

void run_row_pool(TaskSource& source, const RowTask& task, RowSink& sink, const PoolOptions& options) {
  run_row_pool(
      source, [&task]() -> RowTask { return task; }, sink, options);
}

}  // namespace dcmstress::executor
