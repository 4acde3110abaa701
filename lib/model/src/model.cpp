#include "dcmstress/model/model.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace dcmstress::model {

Model::Model(std::string name, std::vector<Body> bodies, std::vector<JointLimits> limits,
             std::vector<Frame> frames)
    : name_(std::move(name)), bodies_(std::move(bodies)), limits_(std::move(limits)),
      frames_(std::move(frames)) {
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
  const auto it = std::find_if(frames_.begin(), frames_.end(),
                               [&](const Frame& frame) { return frame.name == name; });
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

}  // namespace dcmstress::model
