#pragma once
/// @file
/// An SVG heat map: a grid of coloured cells with their values written in them.

#include <string>
#include <vector>

namespace dcmstress::io {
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

}  // namespace dcmstress::io
