#pragma once
/// @file
/// The rules of an output folder, shared by every command that writes one
/// (`run`, `merge`, `max-push`). A folder is identified by campaign.json,
/// the resolved input: a command may continue (resume) the results of the
/// same input, must be told (--force) to replace those of another, and never
/// writes into a non-empty folder that holds no results. campaign.toml is
/// the input file as given.

#include <filesystem>
#include <string>
#include <vector>

#include "dcmstress/io/output_lock.hpp"

namespace dcmstress::executor {

/// What to do with an output folder that already holds results.
enum class ExistingResults {
  Refuse,   ///< only an empty or missing folder is used
  Resume,   ///< the same input's results are continued
  Replace,  ///< the result files of whatever input is there are removed first
};

/// The files that commands write into output folders, which Replace removes
/// (nothing else in the folder is touched).
struct ResultFiles {
  std::vector<std::string> names;         ///< exact file names
  std::vector<std::string> svg_prefixes;  ///< and every <prefix>*.svg
  bool contains(const std::filesystem::path& file) const;
};

/// Creates `out` and locks it (OutputLock: the caller holds the lock for as
/// long as it writes there), checks it may be used as `mode` says, then
/// writes `identity` to campaign.json and copies `input_file` to
/// campaign.toml, in that order, so that a run that fails while writing them
/// can be resumed. The lock file does not make a folder non-empty.
/// @throws dcmstress::InputError naming --out if another process holds it,
///   it holds results it may not touch, or is not a folder.
[[nodiscard]] io::OutputLock prepare_output_folder(const std::filesystem::path& out, const std::string& identity,
                                                   const std::filesystem::path& input_file, ExistingResults mode,
                                                   const ResultFiles& files);

}  // namespace dcmstress::executor
