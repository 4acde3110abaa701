// Campaign parameters: a value's text in episodes.csv (its label for a
// categorical parameter, else the shortest decimal that reads back exactly),
// and lists told apart from distributions.

#include <catch2/catch.hpp>

#include <charconv>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "dcmstress/campaign/campaign_spec.hpp"
#include "dcmstress/campaign/campaign_toml.hpp"

using namespace dcmstress::campaign;

namespace {

Parameter numeric(ParameterSource source) {
  Parameter p;
  p.name = "push.impulse";
  p.source = std::move(source);
  return p;
}

double read_back(const std::string& text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  REQUIRE(ec == std::errc());
  REQUIRE(end == text.data() + text.size());
  return value;
}

}  // namespace

TEST_CASE("a labelled parameter writes its label, others the shortest round-trip decimal", "[campaign_spec]") {
  Parameter phase = numeric(std::vector<double>{0, 1});
  phase.name = "push.phase";
  phase.target = ParameterTarget::Phase;
  phase.labels = {"SS", "DS"};
  CHECK(phase.format(0) == "SS");
  CHECK(phase.format(1) == "DS");
  CHECK_THROWS_AS(phase.format(2), std::out_of_range);

  const Parameter p = numeric(std::vector<double>{10});
  CHECK(p.format(3) == "3");
  CHECK(p.format(0.1) == "0.1");
  CHECK(p.format(-0.5) == "-0.5");
  CHECK(p.format(0.1 + 0.2) == "0.30000000000000004");
  CHECK(p.format(1e-7) == "1e-07");
  CHECK(p.format(123456789012.5) == "123456789012.5");
  CHECK(p.format(2.0 / 3.0) == "0.6666666666666666");
  for (const double v : {0.1 + 0.2, 2.0 / 3.0, 1e-300, 5e-324, 12.345678901234567, -271.828182845904}) {
    INFO(v);
    CHECK(read_back(p.format(v)) == v);
  }
}

TEST_CASE("fixed values and lists are lists; distributions are not", "[campaign_spec]") {
  const Parameter fixed = numeric(std::vector<double>{28});
  CHECK(fixed.is_list());
  CHECK(fixed.values() == std::vector<double>{28});
  const Parameter list = numeric(std::vector<double>{10, 20, 30});
  CHECK(list.is_list());
  CHECK(list.values().size() == 3);
  CHECK(list.values()[2] == 30);
  const Parameter uniform = numeric(Uniform{5, 25});
  CHECK_FALSE(uniform.is_list());
  CHECK_THROWS_AS(uniform.values(), std::bad_variant_access);
  CHECK_FALSE(numeric(Normal{20, 5, 5, 35}).is_list());

  // As a campaign file gives them: a grid is expanded to a list.
  const CampaignSpec spec = parse_campaign_spec(
      "strategies = [\"ankle\"]\nseed = 1\n[push]\nstep = { start = 2, stop = 4, step = 1 }\nphase = \"DS\"\n"
      "direction_deg = 180\nimpulse = { distribution = \"normal\", mean = 20, sd = 5, min = 5, max = 35 }\n"
      "[table]\ny_edges = [5, 35]\n",
      "c.toml");
  REQUIRE(spec.parameters.size() == 6);
  CHECK(spec.parameters[0].name == "push.step");
  CHECK(spec.parameters[0].values() == std::vector<double>{2, 3, 4});
  CHECK(spec.parameters[1].format(spec.parameters[1].values()[0]) == "DS");
  CHECK(spec.parameters[1].target == ParameterTarget::Phase);
  CHECK_FALSE(spec.parameters[4].is_list());
  CHECK(std::get<Normal>(spec.parameters[4].source).sd == 5);
  CHECK_FALSE(spec.parameters[4].swing);
}
