#pragma once
/// @file
/// The messages of an MPI run (MPI_COMM_WORLD), between rank 0,
/// the coordinator, and each other rank, the workers:
///
///   worker -> 0   kRequestTag  empty              a pool thread of the worker is free
///   0 -> worker   kAssignTag   one uint64         the task index to run, or kNoMoreWork
///   worker -> 0   kRecordTag   chars              a finished task as its journal row
///                                                 (line break included)
///   worker -> 0   kDoneTag     empty              the worker's pool has ended; its last
///                                                 message
///
/// Each request gets exactly one reply. A worker thread holds the worker's
/// MPI mutex from its request to the reply, so replies need no addressing
/// beyond the rank. MPI keeps the messages of one rank to another in order,
/// so the coordinator has every record of a worker before its kDoneTag.

#include <cstdint>
#include <limits>

namespace dcmstress::executor::mpi_protocol {

inline constexpr int kCoordinator = 0;
inline constexpr int kRequestTag = 1;
inline constexpr int kAssignTag = 2;
inline constexpr int kRecordTag = 3;
inline constexpr int kDoneTag = 4;
inline constexpr std::uint64_t kNoMoreWork = std::numeric_limits<std::uint64_t>::max();

}  // namespace dcmstress::executor::mpi_protocol
