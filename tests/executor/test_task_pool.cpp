// The task pool: every task of the source runs once on any number of
// threads; a raised stop flag starts no new task; the first exception of a
// task stops the others from starting and reaches the caller.

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include "dcmstress/executor/task_pool.hpp"

using namespace dcmstress::executor;

namespace {

std::vector<std::size_t> indices(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), std::size_t{0});
  return v;
}

/// Collects rows from any thread.
class Rows final : public RowSink {
 public:
  void finished(std::string row) override {
    const std::lock_guard lock(mutex_);
    rows_.push_back(std::move(row));
  }
  std::vector<std::string> sorted() const {
    std::vector<std::string> out = rows_;
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> rows_;
};

}  // namespace

TEST_CASE("every task runs exactly once, on one thread or four", "[task_pool]") {
  for (const unsigned threads : {1u, 4u}) {
    TaskQueue queue(indices(100));
    std::vector<std::atomic<int>> runs(100);
    run_task_pool(queue, [&](std::size_t i) { ++runs[i]; }, {threads, nullptr});
    CHECK(std::all_of(runs.begin(), runs.end(), [](const std::atomic<int>& r) { return r == 1; }));
    CHECK_FALSE(queue.next().has_value());
  }
}

TEST_CASE("the rows of a row pool reach the sink whatever the threads", "[task_pool]") {
  TaskQueue queue({3, 1, 2});
  Rows rows;
  run_row_pool(queue, [](std::size_t i) { return std::to_string(i) + "\n"; }, rows, {3, nullptr});
  CHECK(rows.sorted() == std::vector<std::string>{"1\n", "2\n", "3\n"});
}

TEST_CASE("a raised stop flag starts no task; running ones finish", "[task_pool]") {
  TaskQueue queue(indices(50));
  std::atomic<bool> stop{false};
  std::atomic<int> ran{0};
  run_task_pool(queue,
                [&](std::size_t i) {
                  ++ran;
                  if (i == 4) stop = true;
                },
                {1, &stop});
  CHECK(ran == 5);
  CHECK(queue.next() == std::optional<std::size_t>{5});
}

TEST_CASE("a task's exception stops the pool and is rethrown", "[task_pool]") {
  {
    TaskQueue queue(indices(1000));
    std::atomic<int> ran{0};
    const Task task = [&](std::size_t i) {
      ++ran;
      if (i == 10) throw std::runtime_error("disk full");
    };
    CHECK_THROWS_WITH(run_task_pool(queue, task, {1, nullptr}), "disk full");
    CHECK(ran == 11);
  }
  {
    // Two threads, tasks of 1 ms: the other thread starts at most a few more after the failure.
    TaskQueue queue(indices(1000));
    std::atomic<int> ran{0};
    const Task task = [&](std::size_t i) {
      ++ran;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      if (i == 10) throw std::runtime_error("disk full");
    };
    CHECK_THROWS_WITH(run_task_pool(queue, task, {2, nullptr}), "disk full");
    CHECK(ran < 50);
  }
}
