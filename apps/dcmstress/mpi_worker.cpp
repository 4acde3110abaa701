#include "mpi_worker.hpp"

#include <mpi.h>

#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <string>

#include "dcmstress/campaign/episode_record.hpp"
#include "mpi_protocol.hpp"

namespace dcmstress::app {
namespace {

using namespace mpi_protocol;

/// The coordinator as seen by a worker's pool. One MPI call at a time
/// (MPI_THREAD_SERIALIZED): a request and its reply under one lock.
class CoordinatorLink final : public campaign::EpisodeSource, public campaign::EpisodeSink {
 public:
  explicit CoordinatorLink(const campaign::CampaignSpec& spec) : spec_(spec) {}

  std::optional<std::size_t> next() override {
    std::uint64_t index = kNoMoreWork;
    const std::lock_guard lock(mutex_);
    MPI_Send(nullptr, 0, MPI_BYTE, kCoordinator, kRequestTag, MPI_COMM_WORLD);
    MPI_Recv(&index, 1, MPI_UINT64_T, kCoordinator, kAssignTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index == kNoMoreWork) return std::nullopt;
    return static_cast<std::size_t>(index);
  }

  void finished(const campaign::EpisodeRecord& record) override {
    const std::string row = campaign::episodes_csv_row(spec_, record);
    const std::lock_guard lock(mutex_);
    MPI_Send(row.data(), static_cast<int>(row.size()), MPI_CHAR, kCoordinator, kRecordTag, MPI_COMM_WORLD);
  }

  void leave() {
    const std::lock_guard lock(mutex_);
    MPI_Send(nullptr, 0, MPI_BYTE, kCoordinator, kDoneTag, MPI_COMM_WORLD);
  }

 private:
  const campaign::CampaignSpec& spec_;
  std::mutex mutex_;
};

}  // namespace

void work_for_coordinator(const campaign::RobotAssets& robot, const campaign::CampaignSpec& spec,
                          const campaign::PoolOptions& pool) {
  CoordinatorLink coordinator(spec);
  std::exception_ptr failure;
  try {
    campaign::run_episode_pool(robot, spec, coordinator, coordinator, pool);
  } catch (...) {
    failure = std::current_exception();
  }
  coordinator.leave();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace dcmstress::app
