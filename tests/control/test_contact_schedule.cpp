#include <catch2/catch.hpp>

#include "dcmstress/control/contact_schedule.hpp"
#include "dcmstress/control/gait.hpp"

using namespace dcmstress;
using control::ContactSchedule;
using control::ContactState;

namespace {

const dcm::Timing kTiming{0.5, 0.1, 0.9};

dcm::FootstepPlan plan() {
  control::GaitSpec gait;
  gait.steps = 3;
  return control::plan_gait(gait, {Eigen::Vector3d(0, 0.1, 0), 0.0, dcm::Side::Left},
                            {Eigen::Vector3d(0, -0.1, 0), 0.0, dcm::Side::Right});
}

ContactState at(ContactSchedule& s, double t, const std::array<double, 2>& fz) {
  static const dcm::FootstepPlan p = plan();
  return s.update(dcm::find_phase(kTiming, p.size(), t), p, fz);
}

}  // namespace

TEST_CASE("from standing, both feet carry load until the first lift-off ramp", "[contacts]") {
  ContactSchedule s({}, kTiming);
  CHECK(at(s, -1.0, {400, 400}).share_limit == std::array<double, 2>{1.0, 1.0});
  const ContactState start = at(s, 0.0, {400, 400});
  CHECK(start.share_limit[1] == 1.0);  // footstep 1, the first stance foot (right)
  CHECK(start.share_limit[0] == 1.0);
  const ContactState late = at(s, 0.085, {400, 400});
  CHECK(late.share_limit[1] == 1.0);
  CHECK(late.share_limit[0] == Approx(0.5));  // ramping out, 15 ms before lift-off
}

TEST_CASE("single support: the swing foot carries nothing and follows its task", "[contacts]") {
  ContactSchedule s({}, kTiming);
  const ContactState ss = at(s, 0.3, {0, 700});
  CHECK(ss.share_limit[0] == 0.0);
  CHECK(ss.swing_task[0]);
  CHECK(ss.share_limit[1] == 1.0);
  CHECK_FALSE(ss.swing_task[1]);
}

TEST_CASE("touchdown is confirmed by force, then the landed foot ramps in", "[contacts]") {
  ContactSchedule s({}, kTiming);
  at(s, 0.55, {0, 700});
  // DS of step 1 starts at 0.6 s: the left foot has not touched down yet.
  const ContactState early = at(s, 0.601, {5, 700});
  CHECK(early.share_limit[0] == 0.0);
  CHECK(early.swing_task[0]);
  CHECK(early.share_limit[1] == 1.0);
  at(s, 0.610, {100, 600});  // touchdown at 10 ms
  const ContactState ramp = at(s, 0.625, {300, 400});
  CHECK(ramp.share_limit[0] == Approx(0.5));
  CHECK_FALSE(ramp.swing_task[0]);
}

TEST_CASE("at rest both feet carry load", "[contacts]") {
  ContactSchedule s({}, kTiming);
  const double rest = dcm::walk_duration(kTiming, plan().size());
  CHECK(at(s, rest + 1.0, {400, 400}).share_limit == std::array<double, 2>{1.0, 1.0});
}
