// The whole-body controllers' names read back, and nothing else parses.

#include <catch2/catch.hpp>

#include "dcmstress/control/whole_body_kind.hpp"

using namespace dcmstress;

TEST_CASE("whole-body controller names round-trip", "[control]") {
  for (const control::WholeBodyKind kind : {control::WholeBodyKind::InverseDynamics, control::WholeBodyKind::Qp})
    CHECK(control::whole_body_kind_from_name(control::to_string(kind)) == kind);
  CHECK(control::to_string(control::WholeBodyKind::Qp) == "qp");
  CHECK(control::to_string(control::WholeBodyKind::InverseDynamics) == "inverse-dynamics");
  CHECK_FALSE(control::whole_body_kind_from_name("QP"));
  CHECK_FALSE(control::whole_body_kind_from_name(""));
  CHECK_FALSE(control::whole_body_kind_from_name("inverse dynamics"));
}
