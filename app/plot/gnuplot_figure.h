// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

// Figures of stacked panels over time, drawn from the run directory's CSVs by gnuplot
// (Debian's gnuplot-nox, pngcairo terminal): gnuplot reads the CSVs by column name, so no
// data passes through fdisim.
namespace fdisim::plot {

struct Series {
  std::string csv;     ///< CSV file (header row, first column t_s)
  std::string column;  ///< column name
  std::string label;   ///< legend; empty: the column name
  double scale = 1.0;  ///< multiplies the values (e.g. 180/pi for degrees)
  bool steps = false;  ///< draw as a staircase (flags, indices)
};

struct Line {
  double value = 0.0;
  std::string label;
};

struct Panel {
  std::string ylabel;
  std::vector<Series> series;
  std::vector<Line> lines;  ///< horizontal lines (thresholds)
};

struct Figure {
  std::string title;
  std::vector<Panel> panels;
  int width_px = 1200;
  int panel_height_px = 240;
};

/// Writes `png` (and the gnuplot script next to it as `png + ".gp"`, kept so that a person
/// can restyle the figure). Throws std::runtime_error naming the file when gnuplot fails or
/// is not installed.
void render(const Figure& figure, const std::string& png);

/// The CSV's header row (empty when the file cannot be read).
std::vector<std::string> csv_columns(const std::string& csv);

}  // namespace fdisim::plot
