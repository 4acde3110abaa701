#pragma once
/// @file
/// Episode files (TOML). Schema, with units and defaults, in
/// campaigns/episode-example.toml; every key is optional except where noted,
/// unknown keys are rejected with the nearest valid one.

#include <filesystem>
#include <string>

#include "dcmstress/episode/episode_spec.hpp"

namespace dcmstress::episode {

/// Reads an episode file.
/// @throws dcmstress::InputError naming the file, the line and the key.
EpisodeSpec load_episode_spec(const std::filesystem::path& file);

/// The same from TOML text; `file` names it in messages.
EpisodeSpec parse_episode_spec(const std::string& toml_text, const std::filesystem::path& file);

/// An error message about a key of a spec read from `file` ("key: what"),
/// located: "file:line: key: what" when the file sets the key, else
/// "file: key: what" (a flag or a default gave its value).
/// @throws dcmstress::InputError if the file cannot be read again.
std::string located_in_file(const std::filesystem::path& file, const std::string& message);

/// "SS" or "DS" to a support; throws InputError naming `where` otherwise.
dcm::Support parse_support(const std::string& name, const std::string& where);

/// An engine's name (sim/engine_kind.hpp) to the engine; throws InputError
/// naming `where` and the engines this build has otherwise.
sim::EngineKind parse_engine(const std::string& name, const std::string& where);

/// The whole-body controller of a name (`inverse-dynamics`, `qp`).
/// @throws InputError "where: 'name' is not a whole-body controller (allowed: ...)".
control::WholeBodyKind parse_controller(const std::string& name, const std::string& where);

}  // namespace dcmstress::episode
