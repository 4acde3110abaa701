#pragma once
/// @file
/// Internal to lib/campaign: the part of every manifest.json that describes
/// the tool, its build and the host (`run`, `merge` and `max-push` add what
/// they ran).

#include <string_view>

#include <nlohmann/json.hpp>

namespace dcmstress::campaign {

/// tool, version, git_commit, build_type, cxx_flags, compiler, bullet_version, host.
nlohmann::json build_manifest(std::string_view tool);

}  // namespace dcmstress::campaign
