#include "dcmstress/executor/mpi_run.hpp"

#include <mpi.h>

#include <algorithm>
#include <exception>
#include <functional>
#include <stdexcept>
#include <vector>

#include "dcmstress/exit_status.hpp"
#include "dcmstress/input_error.hpp"
#include "mpi_coordinator.hpp"
#include "mpi_protocol.hpp"
#include "mpi_worker.hpp"

namespace dcmstress::executor {
namespace {

/// MPI_Init_thread on construction, MPI_Finalize on destruction. Threads
/// take turns at MPI calls (MPI_THREAD_SERIALIZED): a worker rank's pool
/// threads under one mutex, on rank 0 only the main thread.
class MpiSession {
 public:
  MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw std::runtime_error(
          "this MPI library does not allow threads to take turns at MPI calls (MPI_THREAD_SERIALIZED)");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  std::size_t size() const { return static_cast<std::size_t>(size_); }

 private:
  int rank_ = 0, size_ = 1;
};

/// A step of the set-up on one rank: what it threw, and the exit status that means.
struct StepResult {
  std::exception_ptr error;
  int status = 0;
  void rethrow_if_failed() const {
    if (error) std::rethrow_exception(error);
  }
};

StepResult attempt(const std::function<void()>& step) {
  try {
    step();
    return {};
  } catch (const InputError&) {
    return {std::current_exception(), 2};
  } catch (const ExitStatus& e) {
    return {std::current_exception(), e.status()};
  } catch (...) {
    return {std::current_exception(), 1};
  }
}

/// The set-up status of every rank, by rank (collective).
std::vector<int> statuses_of_all(const MpiSession& session, const StepResult& own) {
  std::vector<int> all(session.size(), 0);
  int status = own.status;
  MPI_Allgather(&status, 1, MPI_INT, all.data(), 1, MPI_INT, MPI_COMM_WORLD);
  return all;
}

/// Rank 0's set-up status, on every rank (collective; `own` is read on rank 0 only).
int status_of_coordinator(const StepResult& own) {
  int status = own.status;
  MPI_Bcast(&status, 1, MPI_INT, mpi_protocol::kCoordinator, MPI_COMM_WORLD);
  return status;
}

}  // namespace

bool run_under_mpi(const MpiLaunch& launch, MpiRunSteps& steps, const PoolOptions& pool) {
  const MpiSession session;
  if (launch.mpirun_ranks > 1 && session.size() != launch.mpirun_ranks)
    throw InputError(launch.describe() + ", but MPI_Init found " + std::to_string(session.size()) +
                     " rank(s): this dcmstress is linked against another MPI than that of this mpirun (OpenMPI)");
  const bool coordinator = session.rank() == mpi_protocol::kCoordinator;
  const RowTaskFactory task = [&steps] { return steps.thread_task(); };

  const StepResult loaded = attempt([&] { steps.load(); });
  const std::vector<int> load_statuses = statuses_of_all(session, loaded);
  if (coordinator) {
    loaded.rethrow_if_failed();
    const auto failed = std::find_if(load_statuses.begin(), load_statuses.end(), [](int s) { return s != 0; });
    if (failed != load_statuses.end())
      throw ExitStatus(*failed, "rank " + std::to_string(failed - load_statuses.begin()) +
                                    " could not load its input (see its message); nothing was run");
  } else {
    if (load_statuses[mpi_protocol::kCoordinator] == 0) loaded.rethrow_if_failed();
    if (std::any_of(load_statuses.begin(), load_statuses.end(), [](int s) { return s != 0; })) return false;
  }

  if (!coordinator) {
    if (status_of_coordinator({}) != 0) return false;
    work_for_coordinator(task, pool);
    return false;
  }
  PendingTasks pending;
  const StepResult opened = attempt([&] { pending = steps.open_output(session.size()); });
  status_of_coordinator(opened);
  opened.rethrow_if_failed();
  coordinate(session.size(), std::move(pending.todo), task, steps.sink(), pool);
  return true;
}

}  // namespace dcmstress::executor
