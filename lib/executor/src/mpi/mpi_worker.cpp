#include "mpi_worker.hpp"

#include <mpi.h>

#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <string>

#include "mpi_protocol.hpp"

namespace dcmstress::executor {
namespace {

using namespace mpi_protocol;

/// The coordinator as seen by a worker's pool. One MPI call at a time
/// (MPI_THREAD_SERIALIZED): a request and its reply under one lock.
class CoordinatorLink final : public TaskSource, public RowSink {
 public:
  std::optional<std::size_t> next() override {
    std::uint64_t index = kNoMoreWork;
    const std::lock_guard lock(mutex_);
    MPI_Send(nullptr, 0, MPI_BYTE, kCoordinator, kRequestTag, MPI_COMM_WORLD);
    MPI_Recv(&index, 1, MPI_UINT64_T, kCoordinator, kAssignTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index == kNoMoreWork) return std::nullopt;
    return static_cast<std::size_t>(index);
  }

  void finished(std::string row) override {
    const std::lock_guard lock(mutex_);
    MPI_Send(row.data(), static_cast<int>(row.size()), MPI_CHAR, kCoordinator, kRecordTag, MPI_COMM_WORLD);
  }

  void leave() {
    const std::lock_guard lock(mutex_);
    MPI_Send(nullptr, 0, MPI_BYTE, kCoordinator, kDoneTag, MPI_COMM_WORLD);
  }

 private:
  std::mutex mutex_;
};

}  // namespace

void work_for_coordinator(const RowTaskFactory& task, const PoolOptions& pool) {
  CoordinatorLink coordinator;
  std::exception_ptr failure;
  try {
    run_row_pool(coordinator, task, coordinator, pool);
  } catch (...) {
    failure = std::current_exception();
  }
  coordinator.leave();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace dcmstress::executor
