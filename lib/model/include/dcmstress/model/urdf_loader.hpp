#pragma once
/// @file
/// Builds a Model from URDF through urdfdom. Links and joints are looked up by
/// name, never by urdfdom's container order.

#include <filesystem>
#include <span>
#include <string>

#include "dcmstress/model/model.hpp"

namespace dcmstress::model {

/// Reads the URDF file and builds the model, adding the operational frames.
/// Fixed joints are merged into their parent body; revolute and continuous
/// joints get coordinates.
/// @throws dcmstress::InputError naming the file and the element when the file
///   cannot be read or parsed, a joint type is not supported (prismatic,
///   planar, floating), a mass is not positive, an inertia is not positive
///   definite (or violates the triangle inequality), a limit is missing or
///   invalid, an axis is zero, or an operational frame names a missing link
///   or repeats a name.
Model build_model(const std::filesystem::path& urdf_file, std::span<const FrameSpec> frames = {});

/// The same from URDF text; `source` names it in error messages.
Model build_model_from_xml(const std::string& urdf_xml, const std::string& source,
                           std::span<const FrameSpec> frames = {});

}  // namespace dcmstress::model
