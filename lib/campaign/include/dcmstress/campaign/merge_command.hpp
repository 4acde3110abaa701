#pragma once
/// @file
/// `dcmstress merge`: the output folders of the shards of one campaign (each
/// run with --shard K/N) joined into the results of the whole campaign, the
/// same files as one run of it.

#include <filesystem>
#include <ostream>
#include <vector>

namespace dcmstress::campaign {

/// Merges `inputs` into `out` (replacing the campaign results there if
/// `force`); prints the recovery tables and a count to `report`.
/// @throws dcmstress::InputError naming the folder or file when the folders
///   hold different campaigns, disagree on an episode, or miss episodes.
void merge_command(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out, bool force,
                   std::ostream& report);

}  // namespace dcmstress::campaign
