#pragma once
/// @file
/// A worker rank (rank > 0) of an MPI campaign run (mpi_protocol.hpp).

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_pool.hpp"
#include "dcmstress/campaign/robot_assets.hpp"

namespace dcmstress::app {

/// Runs episodes on a pool whose source and sink are the coordinator, until
/// it hands out no more work or `pool.stop` is raised, then tells it that
/// this rank is done (also when the pool failed).
/// @throws the pool's failure, after telling the coordinator.
void work_for_coordinator(const campaign::RobotAssets& robot, const campaign::CampaignSpec& spec,
                          const campaign::PoolOptions& pool);

}  // namespace dcmstress::app
