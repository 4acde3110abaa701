#pragma once
/// @file
/// Internal to lib/campaign: a parsed campaign file read for `run` (every
/// perturbation parameter, no [max_push]) or for `max-push` (the push
/// without its impulse, one push timing, a list of directions; the caller
/// reads [max_push]).

#include <filesystem>

#include <toml++/toml.h>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "strict_toml_table.hpp"

namespace dcmstress::campaign {

enum class CampaignCommand { Run, MaxPush };

/// The top-level keys of a campaign file.
inline const StrictTomlTable::Keys kCampaignKeys = {"robot",        "strategies", "seed",  "samples",
                                                    "stand_time",   "gait",       "push",  "swing_disturbance",
                                                    "termination",  "table",      "max_push"};

/// The campaign of a parsed file.
/// @throws dcmstress::InputError naming the file, the line and the key.
CampaignSpec read_campaign_document(const toml::table& document, const std::filesystem::path& file, CampaignCommand command);

}  // namespace dcmstress::campaign
