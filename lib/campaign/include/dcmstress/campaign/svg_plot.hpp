#pragma once
/// @file
/// A small SVG line-plot writer for result figures: stacked panels sharing
/// the x axis, each with line series, vertical markers and shaded windows.

#include <string>
#include <utility>
#include <vector>

namespace dcmstress::campaign {

struct Series {
  std::string label;
  std::string color = "#1f77b4";
  bool dashed = false;
  std::vector<double> x, y;
};

struct Panel {
  std::string y_label;
  std::vector<Series> series;
};

struct Figure {
  std::string title;
  std::string x_label;
  std::vector<Panel> panels;
  std::vector<double> markers;                           ///< x of thin vertical lines
  std::string marker_label;
  std::vector<std::pair<double, double>> windows;        ///< shaded x intervals
  std::string window_label;
};

/// Text with <, > and & escaped for SVG.
std::string svg_escape(const std::string& text);

/// The figure as a standalone SVG document.
std::string render_svg(const Figure& figure);

/// A grid of coloured cells with their values written in them (e.g. the
/// recovery rate over direction x impulse bins).
struct HeatMap {
  std::string title;
  std::string x_label, y_label;
  std::vector<std::string> x_ticks, y_ticks;  ///< one per column / row
  std::vector<std::vector<double>> values;    ///< [column][row]; NaN: no data (grey)
  double min = 0.0, max = 1.0;                ///< colour scale
  bool diverging = false;                     ///< red below the middle, blue above; else white to green
};

/// The heat map as a standalone SVG document (rows bottom to top).
std::string render_heatmap_svg(const HeatMap& map);

/// One closed line of a polar plot, optionally with a shaded band.
struct PolarSeries {
  std::string label;
  std::string color = "#1f77b4";
  bool dashed = false;
  std::vector<double> angle_deg, radius;  ///< closed in angle order
  std::vector<double> band_low, band_high;  ///< empty, or a band from low to high at each angle
  std::string band_label;
};

/// Values over directions (e.g. the largest recoverable push, like the seed
/// paper's Fig. 5): radius = value from the centre, angle 0 up, increasing
/// counter-clockwise (90 to the left: a top view of a robot facing up).
struct PolarPlot {
  std::string title;
  std::string radius_label;               ///< e.g. "impulse [N s]"
  std::vector<std::string> compass;       ///< names at 0, 90, 180, 270 deg (or empty)
  std::vector<PolarSeries> series;
};

/// The polar plot as a standalone SVG document (spokes every 30 deg, rings at round values).
std::string render_polar_svg(const PolarPlot& plot);

}  // namespace dcmstress::campaign
