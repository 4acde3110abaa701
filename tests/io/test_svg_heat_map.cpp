// The SVG heat map: a standalone, well-formed document with the title,
// labels and ticks escaped; one cell per value, rows drawn bottom to top,
// the value written in each cell but a NaN one, which is grey; white to
// green, or red through white to blue when diverging.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "../xml_well_formed.hpp"
#include "dcmstress/io/svg_heat_map.hpp"

using Catch::Matchers::Contains;
using dcmstress::io::HeatMap;
using dcmstress::io::render_heatmap_svg;
using dcmstress::test::count_of;
using dcmstress::test::xml_problem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// 3 columns x 2 rows, the middle column's bottom cell without data.
HeatMap three_by_two() {
  HeatMap m;
  m.title = R"(rate <ankle> & "step")";
  m.x_label = "direction <deg>";
  m.y_label = "impulse & more";
  m.x_ticks = {"<0", "0 & 90", "\"180\""};
  m.y_ticks = {"10 N s>", "<20>"};
  m.values = {{0.0, 1.0}, {kNaN, 0.5}, {0.25, 0.75}};
  return m;
}

/// The fill of the cell drawn at (x, y), as red, green, blue in [0, 255]; fails the test if there is none.
struct Rgb {
  int r, g, b;
};
Rgb fill_at(const std::string& svg, int x, int y) {
  const std::string cell = "<rect x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\"";
  const std::size_t at = svg.find(cell);
  REQUIRE(at != std::string::npos);
  const std::size_t fill = svg.find("fill=\"#", at);
  REQUIRE(fill != std::string::npos);
  const long hex = std::strtol(svg.substr(fill + 7, 6).c_str(), nullptr, 16);
  return {static_cast<int>(hex >> 16), static_cast<int>((hex >> 8) & 0xff), static_cast<int>(hex & 0xff)};
}

// Cells are 70 x 34 from (110, 50): column i at x = 110 + 70 i, row j of 2 at y = 50 + (1 - j) 34.
constexpr int kX0 = 110, kX1 = 180, kX2 = 250, kBottom = 84, kTop = 50;

}  // namespace

TEST_CASE("the heat map is a standalone, well-formed SVG document with its texts escaped", "[svg_heat_map]") {
  const std::string svg = render_heatmap_svg(three_by_two());
  CHECK(svg.starts_with("<svg"));
  CHECK(svg.ends_with("</svg>\n"));
  CHECK(xml_problem(svg) == "");
  CHECK_THAT(svg, Contains(">rate &lt;ankle&gt; &amp; &quot;step&quot;</text>"));
  CHECK_THAT(svg, Contains(">direction &lt;deg&gt;</text>"));
  CHECK_THAT(svg, Contains(">impulse &amp; more</text>"));
  CHECK_THAT(svg, Contains(">&lt;0</text>"));
  CHECK_THAT(svg, Contains(">0 &amp; 90</text>"));
  CHECK_THAT(svg, Contains(">&quot;180&quot;</text>"));
  CHECK_THAT(svg, Contains(">10 N s&gt;</text>"));
  CHECK_THAT(svg, Contains(">&lt;20&gt;</text>"));
  for (const char* raw : {"<ankle", "<deg", "<0", "<20"}) {
    INFO(raw);
    CHECK(svg.find(raw) == std::string::npos);
  }
}

TEST_CASE("the heat map has one cell per value and writes the value in each but a NaN one", "[svg_heat_map]") {
  const std::string svg = render_heatmap_svg(three_by_two());
  CHECK(count_of(svg, "<rect ") == 1 + 3 * 2);  // the background and the cells
  CHECK(count_of(svg, "stroke=\"white\"") == 3 * 2);
  CHECK(count_of(svg, "<text ") == 1 + 5 + 3 + 2 + 2);  // title, values, ticks, axis labels
  for (const char* value : {">0.00<", ">1.00<", ">0.50<", ">0.25<", ">0.75<"}) {
    INFO(value);
    CHECK(count_of(svg, value) == 1);
  }
  CHECK(svg.find("nan") == std::string::npos);
}

TEST_CASE("a NaN cell is grey; the scale runs from white to green, rows bottom to top", "[svg_heat_map]") {
  const std::string svg = render_heatmap_svg(three_by_two());
  CHECK(count_of(svg, "fill=\"#dddddd\"") == 1);
  const Rgb grey = fill_at(svg, kX1, kBottom);
  CHECK((grey.r == 0xdd && grey.g == 0xdd && grey.b == 0xdd));
  const Rgb min = fill_at(svg, kX0, kBottom);  // values[0][0] = 0: the bottom row
  CHECK((min.r == 255 && min.g == 255 && min.b == 255));
  const Rgb max = fill_at(svg, kX0, kTop);  // values[0][1] = 1: the top row
  CHECK(max.g > max.r);
  CHECK(max.g > max.b);
  const Rgb quarter = fill_at(svg, kX2, kBottom), three_quarters = fill_at(svg, kX2, kTop);
  CHECK(quarter.r > three_quarters.r);  // greener with the value
  // A value beyond the scale takes the colour of its end.
  HeatMap beyond = three_by_two();
  beyond.values[0][1] = 7.0;
  const Rgb clamped = fill_at(render_heatmap_svg(beyond), kX0, kTop);
  CHECK((clamped.r == max.r && clamped.g == max.g && clamped.b == max.b));
}

TEST_CASE("a diverging heat map is red below the middle, white at it, blue above, with signed values",
          "[svg_heat_map]") {
  HeatMap m = three_by_two();
  m.diverging = true;
  m.min = -1.0;
  m.max = 1.0;
  m.values = {{-1.0, 0.0}, {kNaN, 1.0}, {-0.25, 0.25}};
  const std::string svg = render_heatmap_svg(m);
  CHECK(xml_problem(svg) == "");
  const Rgb red = fill_at(svg, kX0, kBottom), white = fill_at(svg, kX0, kTop), blue = fill_at(svg, kX1, kTop);
  CHECK(red.r == 255);
  CHECK(red.g < 128);
  CHECK(red.b < 128);
  CHECK((white.r == 255 && white.g == 255 && white.b == 255));
  CHECK(blue.b == 255);
  CHECK(blue.r < 128);
  const Rgb grey = fill_at(svg, kX1, kBottom);
  CHECK((grey.r == 0xdd && grey.g == 0xdd && grey.b == 0xdd));
  for (const char* value : {">-1.00<", ">+0.00<", ">+1.00<", ">-0.25<", ">+0.25<"}) {
    INFO(value);
    CHECK(count_of(svg, value) == 1);
  }
}
