#pragma once
/// @file
/// manifest.json's common part: the tool, its build and the host (each
/// command adds what it ran), and the time stamps it uses.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace dcmstress::executor {

/// tool, version, git_commit, build_type, cxx_flags, compiler, bullet_version, mujoco_version, host.
nlohmann::json manifest_base(std::string_view tool);

/// UTC now, ISO 8601 to the second ("2026-12-15T03:45:27Z").
std::string utc_now();

}  // namespace dcmstress::executor
