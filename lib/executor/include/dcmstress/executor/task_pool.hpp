#pragma once
/// @file
/// A pool of threads running numbered tasks: each thread, as it frees up,
/// takes the next task index from a TaskSource and runs it. The source says
/// where the work comes from (a local queue for `dcmstress run`; the
/// coordinator rank for an MPI worker), so the pool knows nothing of what a
/// task is or how the work is distributed. A task whose result is one
/// journal row hands it to a RowSink (the journal, or the coordinator rank).

#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace dcmstress::executor {

/// Where a pool takes its tasks from; next() is called from any pool thread.
class TaskSource {
 public:
  virtual ~TaskSource() = default;
  /// The index of the next task to run, or nothing when there is no more work.
  virtual std::optional<std::size_t> next() = 0;
};

/// A fixed list of task indices handed out in order, once each; close()
/// ends it early (thread-safe).
class TaskQueue final : public TaskSource {
 public:
  explicit TaskQueue(std::vector<std::size_t> indices) : indices_(std::move(indices)) {}
  std::optional<std::size_t> next() override;
  void close();

 private:
  std::mutex mutex_;
  std::vector<std::size_t> indices_;
  std::size_t next_ = 0;
};

struct PoolOptions {
  unsigned threads = 1;                     ///< the calling thread is one of them
  const std::atomic<bool>* stop = nullptr;  ///< when set, no new task starts; running ones finish
};

/// Runs task `index`; called from any pool thread.
using Task = std::function<void(std::size_t index)>;

/// Makes the task of one pool thread: called on each thread once, before
/// its first task, so a task may keep state between the tasks of its thread
/// (it is destroyed on that thread when the pool ends).
using TaskFactory = std::function<Task()>;

/// Runs tasks from `source` on `options.threads` threads until the source is
/// empty or `stop` is raised; returns when all are done. An exception of the
/// source or of a task stops every thread from starting another task.
/// @throws the first such exception, once every thread has stopped.
void run_task_pool(TaskSource& source, const TaskFactory& make_task, const PoolOptions& options);

/// run_task_pool with the same task on every thread.
void run_task_pool(TaskSource& source, const Task& task, const PoolOptions& options);

/// Runs task `index` and returns its journal row, line break included; called from any pool thread.
using RowTask = std::function<std::string(std::size_t index)>;

/// Where finished rows go; finished() is called from any pool thread.
class RowSink {
 public:
  virtual ~RowSink() = default;
  /// Takes the row of a finished task.
  virtual void finished(std::string row) = 0;
};

/// Makes the row task of one pool thread (as TaskFactory).
using RowTaskFactory = std::function<RowTask()>;

/// run_task_pool with each task's row handed to `sink`.
void run_row_pool(TaskSource& source, const RowTaskFactory& make_task, RowSink& sink, const PoolOptions& options);

/// run_row_pool with the same task on every thread.
void run_row_pool(TaskSource& source, const RowTask& task, RowSink& sink, const PoolOptions& options);

}  // namespace dcmstress::executor
