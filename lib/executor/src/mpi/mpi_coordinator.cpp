#include "mpi_coordinator.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "mpi_protocol.hpp"

namespace dcmstress::executor {
namespace {

using namespace mpi_protocol;

constexpr std::chrono::milliseconds kProbeInterval{1};

/// The envelope of the next message to this rank, without spinning.
MPI_Status wait_for_message() {
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) return status;
    std::this_thread::sleep_for(kProbeInterval);
  }
}

/// Receives the probed message as text.
std::string receive_text(const MPI_Status& probed) {
  int length = 0;
  MPI_Get_count(&probed, MPI_CHAR, &length);
  std::string text(static_cast<std::size_t>(length), '\0');
  MPI_Recv(text.data(), length, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

/// The messages of the workers, until each has sent kDoneTag.
class WorkerService {
 public:
  WorkerService(TaskQueue& queue, RowSink& sink, const std::atomic<bool>* stop)
      : queue_(queue), sink_(sink), stop_(stop) {}

  void serve(std::size_t workers) {
    while (workers > 0) {
      const MPI_Status message = wait_for_message();
      std::string text = receive_text(message);
      if (message.MPI_TAG == kRequestTag) assign(message.MPI_SOURCE);
      else if (message.MPI_TAG == kRecordTag) journal(std::move(text), message.MPI_SOURCE);
      else if (message.MPI_TAG == kDoneTag) --workers;
    }
  }

  std::exception_ptr failure() const { return failure_; }

 private:
  void assign(int worker) {
    std::uint64_t reply = kNoMoreWork;
    if (!(stop_ && stop_->load()))
      if (const std::optional<std::size_t> index = queue_.next()) reply = *index;
    MPI_Send(&reply, 1, MPI_UINT64_T, worker, kAssignTag, MPI_COMM_WORLD);
  }

  void journal(std::string row, int worker) {
    try {
      if (row.empty() || row.back() != '\n')
        throw std::runtime_error("rank " + std::to_string(worker) + " sent a row without its line break");
      sink_.finished(std::move(row));
    } catch (...) {
      if (!failure_) failure_ = std::current_exception();
      queue_.close();
    }
  }

  TaskQueue& queue_;
  RowSink& sink_;
  const std::atomic<bool>* stop_;
  std::exception_ptr failure_;
};

}  // namespace

void coordinate(std::size_t ranks, std::vector<std::size_t> todo, const RowTaskFactory& task, RowSink& sink,
                const PoolOptions& pool) {
  TaskQueue queue(std::move(todo));
  WorkerService workers(queue, sink, pool.stop);
  std::exception_ptr local_failure;
  {
    const std::jthread local([&] {
      try {
        run_row_pool(queue, task, sink, pool);
      } catch (...) {
        local_failure = std::current_exception();
        queue.close();
      }
    });
    workers.serve(ranks - 1);
  }
  if (local_failure) std::rethrow_exception(local_failure);
  if (workers.failure()) std::rethrow_exception(workers.failure());
}

}  // namespace dcmstress::executor
