#include "mpcgen/sim/report/raster_canvas.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

namespace mpcgen::sim {

namespace {

struct Glyph {
  char c;
  const char* rows;  // 7 rows of 5 pixels, '#' = ink
};

// 5x7 pixel font for the characters plot labels need.
constexpr Glyph kFont[] = {
    {' ', "                                   "},
    {'0', " ### #   ##  ### # ###  ##   # ### "},
    {'1', "  #   ##    #    #    #    #   ### "},
    {'2', " ### #   #    #   #   #   #    ####"},
    {'3', "#####   #   #     #     ##   # ### "},
    {'4', "   #   ##  # # #  # #####   #    # "},
    {'5', "######    ####     #    ##   # ### "},
    {'6', "  ##  #   #    #### #   ##   # ### "},
    {'7', "#####    #   #   #   #    #    #   "},
    {'8', " ### #   ##   # ### #   ##   # ### "},
    {'9', " ### #   ##   # ####    #   #  ##  "},
    {'A', " ### #   ##   #######   ##   ##   #"},
    {'B', "#### #   ##   ##### #   ##   ##### "},
    {'C', " ### #   ##    #    #    #   # ### "},
    {'D', "###  #  # #   ##   ##   ##  # ###  "},
    {'E', "######    #    #### #    #    #####"},
    {'F', "######    #    #### #    #    #    "},
    {'G', " ### #   ##    # ####   ##   # ####"},
    {'H', "#   ##   ##   #######   ##   ##   #"},
    {'I', " ###   #    #    #    #    #   ### "},
    {'J', "  ###   #    #    #    # #  #  ##  "},
    {'K', "#   ##  # # #  ##   # #  #  # #   #"},
    {'L', "#    #    #    #    #    #    #####"},
    {'M', "#   ### ### # ##   ##   ##   ##   #"},
    {'N', "#   ##   ###  ## # ##  ###   ##   #"},
    {'O', " ### #   ##   ##   ##   ##   # ### "},
    {'P', "#### #   ##   ##### #    #    #    "},
    {'Q', " ### #   ##   ##   ## # ##  #  ## #"},
    {'R', "#### #   ##   ##### # #  #  # #   #"},
    {'S', " #####    #     ###     #    ##### "},
    {'T', "#####  #    #    #    #    #    #  "},
    {'U', "#   ##   ##   ##   ##   ##   # ### "},
    {'V', "#   ##   ##   ##   ##   # # #   #  "},
    {'W', "#   ##   ##   ## # ## # ## # # # # "},
    {'X', "#   ##   # # #   #   # # #   ##   #"},
    {'Y', "#   ##   # # #   #    #    #    #  "},
    {'Z', "#####    #   #   #   #   #    #####"},
    {'.', "                         ##   ##   "},
    {',', "                     ##   ##  #    "},
    {'-', "                ###                "},
    {'+', "       #    #  #####  #    #       "},
    {'/', "    #    #   #   #   #   #    #    "},
    {'[', " ###  #    #    #    #    #    ### "},
    {']', " ###    #    #    #    #    #  ### "},
    {'(', "   #   #   #    #    #     #     # "},
    {')', " #     #     #    #    #   #   #   "},
    {'=', "          #####     #####          "},
    {':', "      ##   ##        ##   ##       "},
    {'_', "                              #####"},
    {'%', "##   ##  #   #   #   #   #  ##   ##"},
    {'>', " #     #     #     #   #   #   #   "},
    {'<', "   #   #   #   #     #     #     # "},
    {'^', "  #   # # #   #                    "},
};

const char* glyph_rows(char c) {
  const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const Glyph& g : kFont)
    if (g.c == u) return g.rows;
  return nullptr;
}

}  // namespace

RasterCanvas::RasterCanvas(int width, int height, Colour background)
    : width_(width), height_(height), rgb_(static_cast<std::size_t>(width) * height * 3) {
  fill_rect(0, 0, width - 1, height - 1, background);
}

Colour RasterCanvas::pixel(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void RasterCanvas::set(int x, int y, Colour c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  rgb_[i] = c.r;
  rgb_[i + 1] = c.g;
  rgb_[i + 2] = c.b;
}

void RasterCanvas::fill_rect(int x0, int y0, int x1, int y1, Colour c) {
  for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
    for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) set(x, y, c);
}

void RasterCanvas::line(double x0, double y0, double x1, double y1, Colour c, int thickness, int dash) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(length * 2)));  // half-pixel steps
  const int lo = -(thickness - 1) / 2, hi = thickness / 2;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    // The dash pattern continues across the segments of a polyline.
    if (dash > 0 && std::fmod(dash_phase_ + t * length, 2.0 * dash) >= dash) continue;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dy = lo; dy <= hi; ++dy)
      for (int dx = lo; dx <= hi; ++dx) set(x + dx, y + dy, c);
  }
  dash_phase_ = dash > 0 ? std::fmod(dash_phase_ + length, 2.0 * dash) : 0.0;
}

void RasterCanvas::text(int x, int y, const std::string& s, Colour c, int scale) {
  for (std::size_t k = 0; k < s.size(); ++k) {
    const char* rows = glyph_rows(s[k]);
    const int gx = x + static_cast<int>(k) * 6 * scale;
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col) {
        const bool ink = rows ? rows[row * 5 + col] == '#' : (row == 0 || row == 6 || col == 0 || col == 4);
        if (ink) fill_rect(gx + col * scale, y + row * scale, gx + (col + 1) * scale - 1, y + (row + 1) * scale - 1, c);
      }
  }
}

void RasterCanvas::text_vertical(int x, int y, const std::string& s, Colour c, int scale) {
  for (std::size_t k = 0; k < s.size(); ++k) {
    const char* rows = glyph_rows(s[k]);
    const int gy = y - static_cast<int>(k) * 6 * scale;  // glyphs advance upwards
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col) {
        const bool ink = rows ? rows[row * 5 + col] == '#' : (row == 0 || row == 6 || col == 0 || col == 4);
        // Rotated 90 degrees counter-clockwise: glyph column -> up, glyph row -> right.
        if (ink)
          fill_rect(x + row * scale, gy - (col + 1) * scale + 1, x + (row + 1) * scale - 1, gy - col * scale, c);
      }
  }
}

}  // namespace mpcgen::sim
