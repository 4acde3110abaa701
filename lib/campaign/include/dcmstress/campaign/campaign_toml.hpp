#pragma once
/// @file
/// Campaign files (TOML). Schema, with units, ranges and defaults, in
/// campaigns/campaign-example.toml. Unknown keys (with the nearest valid
/// one), wrong types and out-of-range values are rejected with an InputError
/// "file:line: key: what is wrong (allowed: ...)".

#include <filesystem>
#include <string>

#include "dcmstress/campaign/campaign_spec.hpp"

namespace dcmstress::campaign {

/// Reads a campaign file.
/// @throws dcmstress::InputError naming the file, the line and the key.
CampaignSpec load_campaign_spec(const std::filesystem::path& file);

/// The same from TOML text; `file` names it in messages.
CampaignSpec parse_campaign_spec(const std::string& toml_text, const std::filesystem::path& file);

}  // namespace dcmstress::campaign
