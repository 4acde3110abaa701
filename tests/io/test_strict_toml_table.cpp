// A TOML table read against a schema: syntax errors, unknown keys (with the
// nearest allowed key and the list), missing keys and wrong types are
// InputErrors of the form "file:line: key: what"; numbers are checked
// against their range (an open lower bound excludes it), and vectors,
// number and string arrays, points and named numbers are read whole.

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <toml++/toml.h>

#include "../input_error_message.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/strict_toml_table.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using dcmstress::InputError;
using dcmstress::io::parse_toml;
using dcmstress::io::StrictTomlTable;
using dcmstress::test::input_error_message;

namespace {

const char* const kFile = "c.toml";

// Line numbers matter in the messages: x is on line 1, [push] on line 3.
const char* const kText = R"(x = 2
name = "toro"
[push]
speed = 0.5
phase = "SS"
on = true
v = [0.1,
     0.2,
     9.0]
steps = [1, 2.5, 3]
names = ["ankle", "step"]
polygon = [[0.1, 0.05], [-0.1, 0.05], [-0.1, -0.05]]
joints = { knee = -0.5, hip = 1.0 }
)";

constexpr std::array<std::string_view, 4> kRootKeys{"x", "name", "push", "y"};
constexpr std::array<std::string_view, 9> kPushKeys{"speed", "phase",   "on",     "v",     "steps",
                                                    "names", "polygon", "joints", "offset"};

}  // namespace

TEST_CASE("a syntax error names the file and the line", "[strict_toml_table]") {
  const std::string message = input_error_message([] { parse_toml("a = 1\nb = = 2\n", "bad.toml"); });
  CHECK_THAT(message, StartsWith("bad.toml:2: TOML syntax error"));
  CHECK(parse_toml(kText, kFile).contains("push"));
}

TEST_CASE("an unknown key suggests the nearest allowed one and lists them all", "[strict_toml_table]") {
  const toml::table document = parse_toml("spead = 1\n", kFile);
  CHECK(input_error_message([&] {
          StrictTomlTable(document, kFile, "", {"speed", "phase", "offset"});
        }) == "c.toml:1: spead: unknown key (did you mean 'speed'? allowed here: speed, phase, offset)");

  const toml::table nested = parse_toml("x = 1\n[push]\nspeed = 1\nphse = 2\n", kFile);
  StrictTomlTable root(nested, kFile, "", {"x", "push"});
  CHECK(input_error_message([&] {
          root.table("push", {"speed", "phase"});
        }) == "c.toml:4: push.phse: unknown key (did you mean 'phase'? allowed here: speed, phase)");
  CHECK_NOTHROW(root.table("push", {"speed", "phase", "phse"}));
}

TEST_CASE("a missing key names its table; a wrong type says what was expected and got", "[strict_toml_table]") {
  const toml::table document = parse_toml(kText, kFile);
  StrictTomlTable root(document, kFile, "", kRootKeys);
  StrictTomlTable push = root.table("push", kPushKeys);
  CHECK(input_error_message([&] { root.number("y", 0, 1, "m"); }) ==
        "c.toml:1: y: missing key (required in [top level])");
  CHECK(input_error_message([&] { push.number("offset", 0, 1, "s"); }) ==
        "c.toml:3: push.offset: missing key (required in [push])");
  CHECK(input_error_message([&] { root.string("x"); }) == "c.toml:1: x: expected a string, got an integer");
  CHECK(input_error_message([&] { push.boolean("phase"); }) ==
        "c.toml:5: push.phase: expected a boolean (true or false), got a string");
  CHECK(input_error_message([&] { root.table("name", {}); }) == "c.toml:2: name: expected a table, got a string");
  CHECK(input_error_message([&] { push.number("names", 0, 1, "m"); }) ==
        "c.toml:11: push.names: expected a number in [0, 1] m, got an array");
}

TEST_CASE("numbers are checked against their range; an open lower bound excludes it", "[strict_toml_table]") {
  const toml::table document = parse_toml("zero = 0\nfive = 5\nhalf = 0.5\nnot_a_number = nan\n", kFile);
  StrictTomlTable t(document, kFile, "", {"zero", "five", "half", "not_a_number"});
  CHECK(t.number("zero", 0, 5, "m") == 0.0);
  CHECK(t.number("five", 0, 5, "m", true) == 5.0);  // the upper bound is included
  CHECK(t.number("half", 0, 5, "m", true) == 0.5);
  CHECK(input_error_message([&] { t.number("zero", 0, 5, "m", true); }) ==
        "c.toml:1: zero: 0 is out of range (allowed: (0, 5] m)");
  CHECK(input_error_message([&] { t.number("five", 0, 4.5, "N s"); }) ==
        "c.toml:2: five: 5 is out of range (allowed: [0, 4.5] N s)");
  CHECK(input_error_message([&] { t.number("half", 1, 5, "m"); }) ==
        "c.toml:3: half: 0.5 is out of range (allowed: [1, 5] m)");
  CHECK_THAT(input_error_message([&] { t.number("not_a_number", -1e9, 1e9, "m"); }),
             Contains("not_a_number: nan is out of range"));
}

TEST_CASE("a vector of 3 needs exactly 3 numbers, each in range, named by its line", "[strict_toml_table]") {
  const toml::table document = parse_toml(kText, kFile);
  StrictTomlTable push = StrictTomlTable(document, kFile, "", kRootKeys).table("push", kPushKeys);
  const Eigen::Vector3d v = push.vector<3>("v", -1, 10, "m");
  CHECK(v == Eigen::Vector3d(0.1, 0.2, 9.0));
  CHECK(input_error_message([&] { push.vector<3>("v", -1, 5, "m"); }) ==
        "c.toml:9: push.v: 9 is out of range (allowed: [-1, 5] m)");
  CHECK(input_error_message([&] { push.vector<2>("v", -1, 10, "m"); }) ==
        "c.toml:7: push.v: expected an array of 2 numbers in [-1, 10] m");
  CHECK(input_error_message([&] { push.vector<3>("speed", 0, 1, "m/s", true); }) ==
        "c.toml:4: push.speed: expected an array of 3 numbers in (0, 1] m/s");
}

TEST_CASE("numbers, strings and points are read whole, with their minimum sizes", "[strict_toml_table]") {
  const toml::table document = parse_toml(kText, kFile);
  StrictTomlTable push = StrictTomlTable(document, kFile, "", kRootKeys).table("push", kPushKeys);
  CHECK(push.numbers("steps", 3, 0, 5, "1") == std::vector<double>{1.0, 2.5, 3.0});
  CHECK_THAT(input_error_message([&] { push.numbers("steps", 4, 0, 5, "1"); }),
             Contains("push.steps: expected an array of at least 4 numbers in [0, 5] 1"));
  CHECK_THAT(input_error_message([&] { push.numbers("steps", 1, 1, 5, "1", true); }),
             Contains("push.steps: 1 is out of range (allowed: (1, 5] 1)"));

  CHECK(push.strings("names", 1) == std::vector<std::string>{"ankle", "step"});
  CHECK_THAT(input_error_message([&] { push.strings("names", 3); }),
             Contains("push.names: expected an array of at least 3 strings"));
  CHECK(input_error_message([&] { push.strings("steps", 1); }) ==
        "c.toml:10: push.steps: expected a string, got an integer");

  const std::vector<Eigen::Vector2d> polygon = push.points("polygon", 3, -1, 1, "m");
  REQUIRE(polygon.size() == 3);
  CHECK(polygon[0] == Eigen::Vector2d(0.1, 0.05));
  CHECK(polygon[2] == Eigen::Vector2d(-0.1, -0.05));
  CHECK_THAT(input_error_message([&] { push.points("polygon", 4, -1, 1, "m"); }),
             Contains("push.polygon: expected an array of at least 4 [x, y] pairs, coordinates in [-1, 1] m"));
  CHECK_THAT(input_error_message([&] { push.points("steps", 1, -1, 10, "m"); }),
             Contains("push.steps: expected an array of at least 1 [x, y] pairs"));
  CHECK_THAT(input_error_message([&] { push.points("polygon", 3, 0, 1, "m"); }),
             Contains("push.polygon: -0.1 is out of range (allowed: [0, 1] m)"));
}

TEST_CASE("named numbers keep their names; one out of range is named with its table", "[strict_toml_table]") {
  const toml::table document = parse_toml(kText, kFile);
  StrictTomlTable push = StrictTomlTable(document, kFile, "", kRootKeys).table("push", kPushKeys);
  auto joints = push.named_numbers("joints", -2, 2, "rad");
  std::sort(joints.begin(), joints.end());
  CHECK(joints == std::vector<std::pair<std::string, double>>{{"hip", 1.0}, {"knee", -0.5}});
  CHECK(input_error_message([&] { push.named_numbers("joints", 0, 2, "rad"); }) ==
        "c.toml:13: push.joints.knee: -0.5 is out of range (allowed: [0, 2] rad)");
  CHECK_THAT(input_error_message([&] { push.named_numbers("speed", 0, 2, "rad"); }),
             Contains("push.speed: expected a table of numbers in [0, 2] rad, got a float"));
}

TEST_CASE("where() and error() name the file, the key's line and the dotted key", "[strict_toml_table]") {
  const toml::table document = parse_toml(kText, kFile);
  StrictTomlTable root(document, kFile, "", kRootKeys);
  StrictTomlTable push = root.table("push", kPushKeys);
  CHECK(push.where("phase") == "c.toml:5: push.phase");
  CHECK(push.where("offset") == "c.toml:3: push.offset");  // missing: the table's line
  CHECK(root.where("name") == "c.toml:2: name");
  CHECK(input_error_message([&] { push.error("phase", "'XS' is not a phase (allowed: SS, DS)"); }) ==
        "c.toml:5: push.phase: 'XS' is not a phase (allowed: SS, DS)");
  CHECK_THROWS_AS(root.error("x", "bad"), InputError);
  CHECK(push.has("phase"));
  CHECK_FALSE(push.has("offset"));
  CHECK(push.type("steps") == toml::node_type::array);
  CHECK(root.string("name") == "toro");
  CHECK(push.boolean("on"));
}
