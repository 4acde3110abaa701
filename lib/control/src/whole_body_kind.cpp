#include "dcmstress/control/whole_body_kind.hpp"

namespace dcmstress::control {

std::string_view to_string(WholeBodyKind kind) noexcept {
  switch (kind) {
    case WholeBodyKind::InverseDynamics: return "inverse-dynamics";
    case WholeBodyKind::Qp: return "qp";
  }
  return "inverse-dynamics";
}

std::optional<WholeBodyKind> whole_body_kind_from_name(std::string_view name) noexcept {
  for (const WholeBodyKind kind : {WholeBodyKind::InverseDynamics, WholeBodyKind::Qp})
    if (to_string(kind) == name) return kind;
  return std::nullopt;
}

}  // namespace dcmstress::control
