#pragma once
/// @file
/// The coordinator rank (rank 0) of an MPI campaign run (mpi_protocol.hpp).

#include <cstddef>

#include "dcmstress/campaign/campaign_runner.hpp"
#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/episode_pool.hpp"
#include "dcmstress/campaign/journal.hpp"
#include "dcmstress/campaign/robot_assets.hpp"

namespace dcmstress::app {

/// Runs the pending episodes on a local pool (`pool`) and on the other
/// `ranks - 1` ranks, handing out the next index to whoever asks first, and
/// journals every finished episode as it arrives. The main thread serves the
/// workers; it waits for their messages by probing once a millisecond and
/// sleeping in between, as OpenMPI's blocking receive would spin a core.
/// Once `pool.stop` is raised no rank gets new work. Returns when the local
/// pool and every worker are done.
/// @throws the first failure of the journal (a disk error; no new episode
///   starts after it, the running ones are still journalled if possible).
campaign::RunReport coordinate_campaign(std::size_t ranks, const campaign::RobotAssets& robot,
                                        const campaign::CampaignSpec& spec, campaign::Journal& journal,
                                        campaign::PendingEpisodes pending, campaign::RunObserver& observer,
                                        const campaign::PoolOptions& pool);

}  // namespace dcmstress::app
