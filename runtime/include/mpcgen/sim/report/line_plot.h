// Line plots in the style of the thesis figures: framed axes with ticks and numbers, grid,
// legend, dashed series, optional equal aspect (for the road), drawn with cairo and written as
// PNG (or SVG/PDF).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mpcgen::sim {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct PlotSeries {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  Colour colour;
  int thickness = 2;  // pixels
  int dash = 0;       // pixels; 0 = solid
  int marker = 0;     // diameter of a dot at each point, pixels; 0 = none
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  bool equal_aspect = false;
  int width = 900, height = 600;  // pixels (points for SVG and PDF)
};

enum class PlotFormat { kPng, kSvg, kPdf };

// .svg and .pdf (any case) by their extension; every other name is a PNG.
PlotFormat plot_format_of(const std::string& file);

// The file's bytes. The same plot gives the same PNG and PDF bytes (SVG: the same drawing). Throws
// std::invalid_argument for a size outside 64..8192 pixels, std::runtime_error when cairo fails.
std::string encode_plot(const LinePlot& plot, PlotFormat format);

// Write FILE.tmp.PID, then rename it to FILE: a failed write leaves no FILE and no temporary.
// Throws std::runtime_error "FILE: cannot write the plot: REASON".
void write_plot_png(const std::string& file, const LinePlot& plot);
void write_plot(const std::string& file, const LinePlot& plot);  // in plot_format_of(file)

// "Nice" tick positions (steps of 1, 2 or 5 times a power of ten) covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target_count = 6);

}  // namespace mpcgen::sim
