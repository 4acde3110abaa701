// The SVG line plot: a standalone, well-formed document with the title,
// axis labels, legend, marker and window labels escaped; one polyline and
// one legend line per series of each panel, one marker line and one shaded
// window per panel, and the points inside the panel's frame.

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "../xml_well_formed.hpp"
#include "dcmstress/io/svg_line_plot.hpp"

using Catch::Matchers::Contains;
using dcmstress::io::Figure;
using dcmstress::io::Panel;
using dcmstress::io::render_svg;
using dcmstress::io::Series;
using dcmstress::test::count_of;
using dcmstress::test::xml_problem;

namespace {

const char* const kNasty = R"(a<b & "c">)";
const char* const kNastyEscaped = "a&lt;b &amp; &quot;c&quot;&gt;";

Series ramp(const std::string& label, double slope, bool dashed) {
  Series s;
  s.label = label;
  s.dashed = dashed;
  for (int i = 0; i <= 10; ++i) {
    s.x.push_back(i);
    s.y.push_back(slope * i);
  }
  return s;
}

Figure figure() {
  Figure f;
  f.title = std::string("title ") + kNasty;
  f.x_label = std::string("time <s>");
  f.panels.push_back(Panel{"dcm <x> & y", {ramp("ref <x>", 1.0, false), ramp("\"measured\"", 0.5, true)}});
  f.panels.push_back(Panel{"force [N] > 0", {ramp("f & g", -2.0, false)}});
  f.markers = {2.0, 4.0};
  f.marker_label = "touchdown <td>";
  f.windows = {{5.0, 6.0}};
  f.window_label = "push <& window>";
  return f;
}

}  // namespace

TEST_CASE("the line plot is a standalone, well-formed SVG document", "[svg_line_plot]") {
  const std::string svg = render_svg(figure());
  CHECK(svg.starts_with("<svg"));
  CHECK(svg.ends_with("</svg>\n"));
  CHECK(xml_problem(svg) == "");
  CHECK(render_svg(Figure{}).ends_with("</svg>\n"));
  CHECK(xml_problem(render_svg(Figure{})) == "");
}

TEST_CASE("the line plot escapes the title, labels and legend texts", "[svg_line_plot]") {
  const std::string svg = render_svg(figure());
  CHECK_THAT(svg, Contains(std::string(">title ") + kNastyEscaped + "</text>"));
  CHECK_THAT(svg, Contains(">time &lt;s&gt;</text>"));
  CHECK_THAT(svg, Contains(">dcm &lt;x&gt; &amp; y</text>"));
  CHECK_THAT(svg, Contains(">force [N] &gt; 0</text>"));
  CHECK_THAT(svg, Contains(">ref &lt;x&gt;</text>"));
  CHECK_THAT(svg, Contains(">&quot;measured&quot;</text>"));
  CHECK_THAT(svg, Contains(">f &amp; g</text>"));
  CHECK_THAT(svg, Contains(">touchdown &lt;td&gt;</text>"));
  CHECK_THAT(svg, Contains(">push &lt;&amp; window&gt;</text>"));
  for (const char* raw : {"<b", "<s>", "<x>", "<td>", "<&"}) {
    INFO(raw);
    CHECK(svg.find(raw) == std::string::npos);
  }
}

TEST_CASE("the line plot draws one polyline and legend line per series, markers and windows per panel",
          "[svg_line_plot]") {
  const std::string svg = render_svg(figure());
  CHECK(count_of(svg, "<polyline ") == 3);
  CHECK(count_of(svg, "stroke-dasharray") == 2);        // the dashed series and its legend line
  CHECK(count_of(svg, "stroke=\"#bbbbbb\"") == 2 * 2);  // 2 markers x 2 panels
  CHECK(count_of(svg, "fill=\"#ffb3b3\"") == 1 * 2);    // 1 window x 2 panels
  CHECK(count_of(svg, "<line ") == 2 * 2 + 3);          // markers and legend lines
  // x from 0 to 10: ticks at 0, 5 and 10 under each panel (the y ticks are anchored at their end).
  for (const char* tick : {"0", "5", "10"}) {
    INFO("x tick " << tick);
    CHECK(count_of(svg, std::string("text-anchor=\"middle\">") + tick + "</text>") == 2);
  }
}

TEST_CASE("the points of a series lie inside the panel's frame", "[svg_line_plot]") {
  const std::string svg = render_svg(figure());
  const std::size_t start = svg.find("points=\"");
  REQUIRE(start != std::string::npos);
  std::istringstream points(svg.substr(start + 8, svg.find('"', start + 8) - start - 8));
  int n = 0;
  double previous_x = -1.0;
  for (double x, y; points >> x && points.ignore(1) && points >> y; ++n) {
    CHECK(x >= 70.0);  // the frame of the first panel: x in [70, 740], y in [40, 300]
    CHECK(x <= 740.0);
    CHECK(y >= 40.0);
    CHECK(y <= 300.0);
    CHECK(x > previous_x);
    previous_x = x;
  }
  CHECK(n == 11);
}
