#include "dcmstress/io/svg_polar_plot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "dcmstress/io/xml_escape.hpp"

namespace dcmstress::io {
namespace {

constexpr double kSize = 560, kCentre = 280, kRadius = 200, kLegendTop = 540, kLegendRow = 18;

/// The ring spacing: a round step giving about four rings up to `top`.
double ring_step(double top) {
  const double raw = top / 4.0, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / magnitude;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 2.5 ? 2.5 : m <= 5 ? 5 : 10) * magnitude;
}

struct Frame {
  double outer;  ///< the value at the outer ring
  std::pair<double, double> at(double angle_deg, double value) const {
    const double a = angle_deg * std::numbers::pi / 180.0, r = kRadius * std::max(0.0, value) / outer;
    return {kCentre - r * std::sin(a), kCentre - r * std::cos(a)};
  }
};

/// The points of a closed line in angle order, as "x,y x,y ...".
std::string points(const Frame& frame, const std::vector<double>& angle, const std::vector<double>& value,
                   bool reverse) {
  std::vector<std::size_t> order(angle.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::fmod(std::fmod(angle[a], 360.0) + 360.0, 360.0) < std::fmod(std::fmod(angle[b], 360.0) + 360.0, 360.0);
  });
  if (reverse) std::reverse(order.begin(), order.end());
  std::ostringstream o;
  o.precision(6);
  for (std::size_t i : order) {
    const auto [x, y] = frame.at(angle[i], value[i]);
    o << x << "," << y << " ";
  }
  return o.str();
}

}  // namespace

std::string render_polar_svg(const PolarPlot& plot) {
  double top = 0.0;
  std::size_t legend_rows = 0;
  for (const PolarSeries& s : plot.series) {
    for (double v : s.radius) top = std::max(top, v);
    for (double v : s.band_high) top = std::max(top, v);
    legend_rows += s.band_high.empty() ? 1 : 2;
  }
  if (!(top > 0.0)) top = 1.0;
  const double step = ring_step(top);
  const Frame frame{std::ceil(top / step - 1e-9) * step};
  const double height = kLegendTop + kLegendRow * static_cast<double>(legend_rows) + 10;

  std::ostringstream o;
  o.precision(6);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kSize << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << kSize / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">" << xml_escape(plot.title)
    << "</text>\n";
  for (double r = step; r <= frame.outer + 1e-9; r += step) {
    o << "<circle cx=\"" << kCentre << "\" cy=\"" << kCentre << "\" r=\"" << kRadius * r / frame.outer
      << "\" fill=\"none\" stroke=\"#cccccc\"/>\n";
    const auto [x, y] = frame.at(15.0, r);
    o << "<text x=\"" << x << "\" y=\"" << y << "\" fill=\"#777777\" font-size=\"10\">" << r << "</text>\n";
  }
  for (int a = 0; a < 360; a += 30) {
    const auto [x, y] = frame.at(a, frame.outer);
    const auto [lx, ly] = frame.at(a, frame.outer * 1.1);
    o << "<line x1=\"" << kCentre << "\" y1=\"" << kCentre << "\" x2=\"" << x << "\" y2=\"" << y
      << "\" stroke=\"#dddddd\"/>\n<text x=\"" << lx << "\" y=\"" << ly + 4 << "\" text-anchor=\"middle\">" << a
      << "&#176;";
    if (a % 90 == 0 && plot.compass.size() == 4) o << " " << xml_escape(plot.compass[static_cast<std::size_t>(a / 90)]);
    o << "</text>\n";
  }
  o << "<text x=\"" << kCentre << "\" y=\"" << kCentre + kRadius + 46
    << "\" text-anchor=\"middle\" fill=\"#777777\">radius: " << xml_escape(plot.radius_label) << "</text>\n";
  double legend_y = kLegendTop;
  for (const PolarSeries& s : plot.series) {
    if (!s.band_high.empty()) {
      o << "<path fill=\"" << s.color << "\" fill-opacity=\"0.18\" fill-rule=\"evenodd\" stroke=\"none\" d=\"M "
        << points(frame, s.angle_deg, s.band_high, false) << "Z M " << points(frame, s.angle_deg, s.band_low, true)
        << "Z\"/>\n"
        << "<rect x=\"20\" y=\"" << legend_y - 8 << "\" width=\"24\" height=\"10\" fill=\"" << s.color
        << "\" fill-opacity=\"0.18\"/>\n<text x=\"50\" y=\"" << legend_y + 2 << "\">" << xml_escape(s.band_label)
        << "</text>\n";
      legend_y += kLegendRow;
    }
    o << "<polygon fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"1.8\""
      << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << " points=\"" << points(frame, s.angle_deg, s.radius, false)
      << "\"/>\n";
    for (std::size_t i = 0; i < s.radius.size(); ++i) {
      const auto [x, y] = frame.at(s.angle_deg[i], s.radius[i]);
      o << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"2.5\" fill=\"" << s.color << "\"/>\n";
    }
    o << "<line x1=\"20\" x2=\"44\" y1=\"" << legend_y - 3 << "\" y2=\"" << legend_y - 3 << "\" stroke=\"" << s.color
      << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n<text x=\"50\" y=\""
      << legend_y + 2 << "\">" << xml_escape(s.label) << "</text>\n";
    legend_y += kLegendRow;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace dcmstress::io
