#pragma once
/// @file
/// `dcmstress robot info|check DIR`: a robot folder loaded (robot.toml, the
/// URDF's model with the sole frames, the nominal stance) and described.

#include <filesystem>
#include <string>

namespace dcmstress::robot {

/// The summary of the folder: name, URDF, mass, joints with limits and
/// stance angles, links, nominal stance, feet, step limits.
/// @throws dcmstress::InputError naming the file and key or element at fault.
std::string robot_info_text(const std::filesystem::path& folder);

/// One line "DIR: OK (name, N joints, M kg, nominal stance found)".
/// @throws dcmstress::InputError naming the file and key or element at fault.
std::string robot_check_text(const std::filesystem::path& folder);

}  // namespace dcmstress::robot
