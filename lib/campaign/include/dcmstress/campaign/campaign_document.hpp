#pragma once
/// @file
/// A parsed campaign file read for `run` (every
/// perturbation parameter, no [max_push]) or for `max-push` (the push
/// without its impulse, one push timing, a list of directions; the caller
/// reads [max_push]).

#include <filesystem>
#include <functional>

#include <toml++/toml.h>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/io/strict_toml_table.hpp"

namespace dcmstress::campaign {

enum class CampaignCommand { Run, MaxPush };

/// Reads the top-level table of a campaign file besides the campaign (max-push: [max_push]).
using CampaignExtras = std::function<void(io::StrictTomlTable& root)>;

/// The campaign of a parsed file; `extras` (if any) is called last with its top-level table.
/// @throws dcmstress::InputError naming the file, the line and the key.
CampaignSpec read_campaign_document(const toml::table& document, const std::filesystem::path& file,
                                    CampaignCommand command, const CampaignExtras& extras = {});

}  // namespace dcmstress::campaign
