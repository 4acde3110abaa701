#include "dcmstress/model/model.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

#include "dcmstress/input_error.hpp"

namespace dcmstress::model {

Model::Model(std::string name, std::vector<Body> bodies, std::vector<JointLimits> limits, std::vector<Frame> frames)
    : name_(std::move(name)), bodies_(std::move(bodies)), limits_(std::move(limits)), frames_(std::move(frames)) {
  assert(!bodies_.empty() && limits_.size() + 1 == bodies_.size());
  for (std::size_t i = 1; i < bodies_.size(); ++i) {
    assert(bodies_[i].parent < i);
    joint_names_.push_back(bodies_[i].joint_name);
  }
  for (auto& body : bodies_) {
    body.subtree_mass = body.inertia.mass;
  }
  for (std::size_t i = bodies_.size() - 1; i > 0; --i) {
    bodies_[bodies_[i].parent].subtree_mass += bodies_[i].subtree_mass;
  }
}

std::optional<FrameId> Model::find_frame(std::string_view name) const {
  const auto it = std::find_if(frames_.begin(), frames_.end(), [&](const Frame& frame) { return frame.name == name; });
  if (it == frames_.end()) {
    return std::nullopt;
  }
  return static_cast<FrameId>(it - frames_.begin());
}

std::optional<int> Model::find_joint(std::string_view name) const {
  const auto it = std::find(joint_names_.begin(), joint_names_.end(), name);
  if (it == joint_names_.end()) {
    return std::nullopt;
  }
  return static_cast<int>(it - joint_names_.begin());
}

Model add_frames(const Model& model, std::span<const FrameSpec> frames, const std::string& source) {
  std::vector<Frame> all = model.frames();
  for (const FrameSpec& spec : frames) {
    const auto link = std::find_if(all.begin(), all.end(), [&](const Frame& f) { return f.name == spec.link; });
    if (link == all.end()) {
      throw InputError(source + ": frame '" + spec.name + "' is attached to link '" + spec.link +
                       "', which the robot does not have");
    }
    if (std::any_of(all.begin(), all.end(), [&](const Frame& f) { return f.name == spec.name; })) {
      throw InputError(source + ": frame name '" + spec.name + "' is already taken by a link or frame");
    }
    all.push_back({spec.name, link->body, link->X_body_frame * spec.X_link_frame});
  }
  return Model(model.name(), model.bodies(), model.joint_limits(), std::move(all));
}

}  // namespace dcmstress::model
