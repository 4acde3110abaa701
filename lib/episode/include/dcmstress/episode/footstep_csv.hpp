#pragma once
/// @file
/// Footstep files: CSV with the header `side,x,y,yaw_deg`, one footstep a
/// row, in the index convention of dcmstress/dcm/footstep_plan.hpp: row 1 is
/// the initial position of the foot that swings first, row 2 the first
/// stance foot, then the landings in order. side is L, R, left or right (any
/// case), x and y in m (world frame, z = 0), yaw_deg in degrees. Sides must
/// alternate; at least 3 footsteps. Blank lines are skipped.

#include <filesystem>
#include <istream>
#include <string>

#include "dcmstress/dcm/footstep_plan.hpp"

namespace dcmstress::episode {

/// @throws dcmstress::InputError naming the file, the line and the problem.
dcm::FootstepPlan read_footstep_csv(const std::filesystem::path& file);

/// Parses footsteps from a stream; `source` names it in error messages.
/// @throws dcmstress::InputError naming the source, the line and the problem.
dcm::FootstepPlan parse_footstep_csv(std::istream& in, const std::string& source);

}  // namespace dcmstress::episode
