#pragma once
/// @file
/// An SVG polar plot of values over directions, with optional shaded bands.

#include <string>
#include <vector>

namespace dcmstress::io {
/// One closed line of a polar plot, optionally with a shaded band.
struct PolarSeries {
  std::string label;
  std::string color = "#1f77b4";
  bool dashed = false;
  std::vector<double> angle_deg, radius;    ///< closed in angle order
  std::vector<double> band_low, band_high;  ///< empty, or a band from low to high at each angle
  std::string band_label;
};

/// Values over directions (e.g. the largest recoverable push, like the seed
/// paper's Fig. 5): radius = value from the centre, angle 0 up, increasing
/// counter-clockwise (90 to the left: a top view of a robot facing up).
struct PolarPlot {
  std::string title;
  std::string radius_label;          ///< e.g. "impulse [N s]"
  std::vector<std::string> compass;  ///< names at 0, 90, 180, 270 deg (or empty)
  std::vector<PolarSeries> series;
};

/// The polar plot as a standalone SVG document (spokes every 30 deg, rings at round values).
std::string render_polar_svg(const PolarPlot& plot);

}  // namespace dcmstress::io
