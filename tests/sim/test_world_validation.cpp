// World and BodyError fields out of range are InputErrors naming the field, the value and what is
// allowed; defaults are recognised as such.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "dcmstress/input_error.hpp"
#include "dcmstress/sim/simulator.hpp"
#include "urdf_fixture.hpp"

using namespace dcmstress::sim;
using Catch::Matchers::Contains;
using dcmstress::sim::test::input_error_message;
using dcmstress::sim::test::kMiniBiped;
using dcmstress::sim::test::load_urdf;
using dcmstress::sim::test::on_engine;

namespace {

HeightField flat_field(int nx, int ny) {
  HeightField h;
  h.nx = nx;
  h.ny = ny;
  h.heights.assign(static_cast<std::size_t>(nx) * ny, 0.0);
  return h;
}

std::string world_error(const World& world) {
  return input_error_message([&] { Simulator(*load_urdf(kMiniBiped), on_engine(EngineKind::kBullet), world); });
}

std::string body_error(const BodyError& error) {
  return input_error_message(
      [&] { Simulator(*load_urdf(kMiniBiped), on_engine(EngineKind::kMujoco), World{}, error); });
}

}  // namespace

TEST_CASE("default worlds and body errors are recognised", "[sim][world]") {
  CHECK(World{}.is_default());
  CHECK(BodyError{}.is_default());
  World raised;
  raised.base_height = 0.01;
  CHECK_FALSE(raised.is_default());
  World soft;
  soft.compliance = Compliance{};
  CHECK_FALSE(soft.is_default());
  BodyError heavy;
  heavy.payload_mass = 1.0;
  CHECK_FALSE(heavy.is_default());
  const Simulator sim(*load_urdf(kMiniBiped), on_engine(EngineKind::kBullet), raised);
  CHECK(sim.world().base_height == 0.01);
}

TEST_CASE("world fields out of range name the field and the allowed range", "[sim][world]") {
  World w;
  w.base_height = 11.0;
  CHECK_THAT(world_error(w), Contains("World.base_height: 11 is out of range (allowed: [-10, 10] m)"));

  w = World{};
  w.boxes.resize(2);
  w.boxes[0].half_size = Eigen::Vector3d(0.1, 0.1, 0.1);
  w.boxes[1].half_size = Eigen::Vector3d(0.1, 0.0, 0.1);
  CHECK_THAT(world_error(w), Contains("World.boxes[1].half_size: 0 is out of range (allowed: (0, 100] m)"));
  w.boxes[1].half_size = Eigen::Vector3d(0.1, 0.1, 0.1);
  w.boxes[1].X_W_box.linear() *= 2.0;
  CHECK_THAT(world_error(w), Contains("World.boxes[1].X_W_box: its rotation is not a rotation matrix"));

  w = World{};
  w.height_field = flat_field(1, 5);
  CHECK_THAT(world_error(w), Contains("World.height_field.nx: 1 is out of range (allowed: [2, 1e+06] vertices)"));
  w.height_field = flat_field(3, 3);
  w.height_field->heights.pop_back();
  CHECK_THAT(world_error(w), Contains("World.height_field.heights: 8 heights (allowed: nx * ny = 9)"));
  w.height_field = flat_field(3, 3);
  w.height_field->heights[4] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(world_error(w), Contains("World.height_field.heights[4]: nan is out of range"));
  w.height_field = flat_field(3, 3);
  w.height_field->cell = 0.0;
  CHECK_THAT(world_error(w), Contains("World.height_field.cell: 0 is out of range (allowed: (0, 10] m)"));

  w = World{};
  w.compliance = Compliance{-1.0, 10.0};
  CHECK_THAT(world_error(w), Contains("World.compliance.stiffness: -1 is out of range (allowed: (0, 1e+09] N/m)"));
  w.compliance = Compliance{1e5, 0.1};
  CHECK_THAT(world_error(w), Contains("World.compliance.damping: 0.1 is out of range (allowed: [0.4, 1e+07] N s/m)"));
}

TEST_CASE("body error fields out of range name the field and the allowed range", "[sim][world]") {
  BodyError e;
  e.mass_scale = 0.0;
  CHECK_THAT(body_error(e), Contains("BodyError.mass_scale: 0 is out of range (allowed: (0, 10])"));
  e = BodyError{};
  e.payload_mass = -1.0;
  CHECK_THAT(body_error(e), Contains("BodyError.payload_mass: -1 is out of range (allowed: [0, 1000] kg)"));
  e.payload_mass = 5.0;
  e.payload_link = "pelvis";
  e.p_link_payload = Eigen::Vector3d(0.0, 0.0, 2.5);
  CHECK_THAT(body_error(e), Contains("BodyError.p_link_payload (distance from the link origin): 2.5 is out of range"));
  e.p_link_payload = Eigen::Vector3d(0.0, 0.0, 0.1);
  e.payload_link = "tail";
  CHECK_THAT(body_error(e), Contains("BodyError.payload_link: 'tail' is not a link of the URDF"));
}
