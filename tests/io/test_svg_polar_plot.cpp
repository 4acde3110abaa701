// The SVG polar plot: a standalone, well-formed document with the title,
// radius label, compass names and legend texts escaped; one closed polygon
// and one dot per value of each series, one shaded band per series that has
// one; angle 0 points up and 90 to the left; rings at round values.

#include <catch2/catch.hpp>

#include <string>

#include "../xml_well_formed.hpp"
#include "dcmstress/io/svg_polar_plot.hpp"

using Catch::Matchers::Contains;
using dcmstress::io::PolarPlot;
using dcmstress::io::PolarSeries;
using dcmstress::io::render_polar_svg;
using dcmstress::test::count_of;
using dcmstress::test::xml_problem;

namespace {

PolarPlot two_series() {
  PolarPlot p;
  p.title = R"(max push <N s> & "timing")";
  p.radius_label = "impulse [N s] <max>";
  p.compass = {"front <F>", "left & L", "back", "right \"R\""};
  PolarSeries ankle;
  ankle.label = "ankle <a>";
  ankle.angle_deg = {0, 90, 180, 270};
  ankle.radius = {10, 10, 5, 5};
  PolarSeries step;
  step.label = "step & \"b\"";
  step.color = "#ff7f0e";
  step.dashed = true;
  step.angle_deg = {270, 0, 180, 90};  // drawn in angle order whatever the order given
  step.radius = {4, 4, 4, 4};
  step.band_low = {3, 3, 3, 3};
  step.band_high = {6, 6, 6, 6};
  step.band_label = "min <-> max";
  p.series = {ankle, step};
  return p;
}

}  // namespace

TEST_CASE("the polar plot is a standalone, well-formed SVG document with its texts escaped", "[svg_polar_plot]") {
  const std::string svg = render_polar_svg(two_series());
  CHECK(svg.starts_with("<svg"));
  CHECK(svg.ends_with("</svg>\n"));
  CHECK(xml_problem(svg) == "");
  CHECK_THAT(svg, Contains(">max push &lt;N s&gt; &amp; &quot;timing&quot;</text>"));
  CHECK_THAT(svg, Contains(">radius: impulse [N s] &lt;max&gt;</text>"));
  CHECK_THAT(svg, Contains(">0&#176; front &lt;F&gt;</text>"));
  CHECK_THAT(svg, Contains(">90&#176; left &amp; L</text>"));
  CHECK_THAT(svg, Contains(">180&#176; back</text>"));
  CHECK_THAT(svg, Contains(">270&#176; right &quot;R&quot;</text>"));
  CHECK_THAT(svg, Contains(">ankle &lt;a&gt;</text>"));
  CHECK_THAT(svg, Contains(">step &amp; &quot;b&quot;</text>"));
  CHECK_THAT(svg, Contains(">min &lt;-&gt; max</text>"));
  for (const char* raw : {"<N s", "<F>", "<max", "<a>", "<->"}) {
    INFO(raw);
    CHECK(svg.find(raw) == std::string::npos);
  }
  CHECK(xml_problem(render_polar_svg(PolarPlot{})) == "");
}

TEST_CASE("the polar plot has a polygon per series, a dot per value and a band where given", "[svg_polar_plot]") {
  const std::string svg = render_polar_svg(two_series());
  CHECK(count_of(svg, "<polygon ") == 2);
  CHECK(count_of(svg, "r=\"2.5\"") == 4 + 4);
  CHECK(count_of(svg, "<path ") == 1);
  CHECK(count_of(svg, "Z M ") == 1);                 // the band: outer line, then inner line
  CHECK(count_of(svg, "stroke-dasharray") == 2);     // the dashed polygon and its legend line
  CHECK(count_of(svg, "stroke=\"#dddddd\"") == 12);  // spokes every 30 deg
  // Values up to 10: rings every 2.5 up to 10.
  CHECK(count_of(svg, "stroke=\"#cccccc\"") == 4);
  CHECK_THAT(svg, Contains(">7.5</text>"));
  // Three legend rows (ankle; step and its band) below the plot.
  CHECK_THAT(svg, Contains("height=\"604\""));
  // No compass names unless there are four.
  PolarPlot unnamed = two_series();
  unnamed.compass = {"front"};
  CHECK_THAT(render_polar_svg(unnamed), Contains(">0&#176;</text>"));
}

TEST_CASE("angle 0 points up, 90 to the left, 270 to the right; the outer ring is the largest value",
          "[svg_polar_plot]") {
  const std::string svg = render_polar_svg(two_series());
  // Centre (280, 280), outer ring (value 10) at radius 200.
  CHECK_THAT(svg, Contains("<circle cx=\"280\" cy=\"80\" r=\"2.5\""));   // 0 deg, 10
  CHECK_THAT(svg, Contains("<circle cx=\"80\" cy=\"280\" r=\"2.5\""));   // 90 deg, 10
  CHECK_THAT(svg, Contains("<circle cx=\"280\" cy=\"380\" r=\"2.5\""));  // 180 deg, 5
  CHECK_THAT(svg, Contains("<circle cx=\"380\" cy=\"280\" r=\"2.5\""));  // 270 deg, 5
  CHECK_THAT(svg, Contains("<circle cx=\"280\" cy=\"280\" r=\"200\""));  // the outer ring
  // The step series given out of order is drawn 0, 90, 180, 270: up, left, down, right.
  CHECK_THAT(svg, Contains("points=\"280,200 200,280 280,360 360,280 \""));
}
