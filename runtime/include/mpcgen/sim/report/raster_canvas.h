// An RGB raster with lines and a built-in 5x7 pixel font: just enough to draw line plots.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mpcgen::sim {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
};

class RasterCanvas {
 public:
  RasterCanvas(int width, int height, Colour background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }
  Colour pixel(int x, int y) const;

  void set(int x, int y, Colour c);  // ignores points outside
  void fill_rect(int x0, int y0, int x1, int y1, Colour c);
  // A line `thickness` pixels wide; `dash` > 0 draws dash-pixel-long dashes with equal gaps.
  void line(double x0, double y0, double x1, double y1, Colour c, int thickness = 1, int dash = 0);
  // Text with its top-left corner at (x, y); glyphs 5x7 pixels times `scale`, 1 pixel spacing.
  // Lower case prints as upper case; characters without a glyph print as a box.
  void text(int x, int y, const std::string& s, Colour c, int scale = 1);
  // The same text turned 90 degrees counter-clockwise (for a y-axis label), reading upwards from
  // its bottom-left corner (x, y).
  void text_vertical(int x, int y, const std::string& s, Colour c, int scale = 1);
  static int text_width(const std::string& s, int scale = 1) { return static_cast<int>(s.size()) * 6 * scale; }
  static int text_height(int scale = 1) { return 7 * scale; }

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
  double dash_phase_ = 0.0;
};

}  // namespace mpcgen::sim
