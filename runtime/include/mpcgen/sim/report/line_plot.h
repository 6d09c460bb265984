// Line plots in the style of the thesis figures: framed axes with ticks and numbers, grid,
// legend, optional equal aspect (for the road), rendered to a PNG.
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/report/raster_canvas.h"

namespace mpcgen::sim {

struct PlotSeries {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  Colour colour;
  int thickness = 2;
  int dash = 0;  // pixels; 0 = solid
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  bool equal_aspect = false;
  int width = 900, height = 600;
};

RasterCanvas render(const LinePlot& plot);
void write_plot_png(const std::string& file, const LinePlot& plot);

// "Nice" tick positions (steps of 1, 2 or 5 times a power of ten) covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target_count = 6);

}  // namespace mpcgen::sim
