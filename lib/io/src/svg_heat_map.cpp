#include "dcmstress/io/svg_heat_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "dcmstress/io/xml_escape.hpp"

namespace dcmstress::io {
namespace {

constexpr double kLeft = 110, kTop = 50, kRight = 30, kBottom = 70, kCellW = 70, kCellH = 34;

std::string rgb(double r, double g, double b) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", static_cast<int>(std::lround(255 * r)),
                static_cast<int>(std::lround(255 * g)), static_cast<int>(std::lround(255 * b)));
  return buffer;
}

/// The colour of a value scaled to t in [0, 1].
std::string colour(double t, bool diverging) {
  t = std::clamp(t, 0.0, 1.0);
  if (!diverging) return rgb(1.0 - 0.8 * t, 1.0 - 0.35 * t, 1.0 - 0.8 * t);  // white to green
  if (t < 0.5) {
    const double u = (0.5 - t) * 2.0;  // red side
    return rgb(1.0, 1.0 - 0.7 * u, 1.0 - 0.7 * u);
  }
  const double u = (t - 0.5) * 2.0;  // blue side
  return rgb(1.0 - 0.7 * u, 1.0 - 0.5 * u, 1.0);
}

}  // namespace

std::string render_heatmap_svg(const HeatMap& m) {
  const std::size_t columns = m.x_ticks.size(), rows = m.y_ticks.size();
  const double width = kLeft + columns * kCellW + kRight, height = kTop + rows * kCellH + kBottom;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << width / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">" << xml_escape(m.title)
    << "</text>\n";
  for (std::size_t i = 0; i < columns; ++i) {
    for (std::size_t j = 0; j < rows; ++j) {
      const double v = m.values.at(i).at(j);
      const double x = kLeft + i * kCellW, y = kTop + (rows - 1 - j) * kCellH;
      const std::string fill = std::isnan(v) ? "#dddddd" : colour((v - m.min) / (m.max - m.min), m.diverging);
      o << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << kCellW << "\" height=\"" << kCellH << "\" fill=\""
        << fill << "\" stroke=\"white\"/>\n";
      if (!std::isnan(v)) {
        char text[32];
        std::snprintf(text, sizeof text, m.diverging ? "%+.2f" : "%.2f", v);
        o << "<text x=\"" << x + kCellW / 2 << "\" y=\"" << y + kCellH / 2 + 4 << "\" text-anchor=\"middle\">" << text
          << "</text>\n";
      }
    }
  }
  for (std::size_t i = 0; i < columns; ++i)
    o << "<text x=\"" << kLeft + (i + 0.5) * kCellW << "\" y=\"" << kTop + rows * kCellH + 18
      << "\" text-anchor=\"middle\">" << xml_escape(m.x_ticks[i]) << "</text>\n";
  for (std::size_t j = 0; j < rows; ++j)
    o << "<text x=\"" << kLeft - 8 << "\" y=\"" << kTop + (rows - 1 - j + 0.5) * kCellH + 4 << "\" text-anchor=\"end\">"
      << xml_escape(m.y_ticks[j]) << "</text>\n";
  o << "<text x=\"" << kLeft + columns * kCellW / 2 << "\" y=\"" << height - 20 << "\" text-anchor=\"middle\">"
    << xml_escape(m.x_label) << "</text>\n"
    << "<text transform=\"translate(20," << kTop + rows * kCellH / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << xml_escape(m.y_label) << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace dcmstress::io
