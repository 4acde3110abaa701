#pragma once
/// @file
/// A small SVG line-plot writer for result figures: stacked panels sharing
/// the x axis, each with line series, vertical markers and shaded windows.

#include <string>
#include <utility>
#include <vector>

namespace dcmstress::io {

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
  std::vector<double> markers;  ///< x of thin vertical lines
  std::string marker_label;
  std::vector<std::pair<double, double>> windows;  ///< shaded x intervals
  std::string window_label;
};

/// The figure as a standalone SVG document.
std::string render_svg(const Figure& figure);

}  // namespace dcmstress::io
