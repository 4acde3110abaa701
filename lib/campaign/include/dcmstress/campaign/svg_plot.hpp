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

}  // namespace dcmstress::campaign
