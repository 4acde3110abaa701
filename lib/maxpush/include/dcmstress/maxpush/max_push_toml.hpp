#pragma once
/// @file
/// Max-push campaign files (TOML): a campaign file (campaign_toml.hpp) whose
/// [push] has no impulse and one timing, with an optional [max_push] table
/// (schema in campaigns/campaign-example.toml). Errors are InputErrors
/// "file:line: key: what is wrong (allowed: ...)".

#include <filesystem>
#include <string>

#include "dcmstress/maxpush/max_push_spec.hpp"

namespace dcmstress::maxpush {

/// Reads a max-push campaign file (the timings planned).
/// @throws dcmstress::InputError naming the file, the line and the key.
MaxPushSpec load_max_push_spec(const std::filesystem::path& file);

/// The same from TOML text; `file` names it in messages.
MaxPushSpec parse_max_push_spec(const std::string& toml_text, const std::filesystem::path& file);

}  // namespace dcmstress::maxpush
