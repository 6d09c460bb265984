#include "mpcgen/sim/report/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mpcgen/sim/report/png_writer.h"

namespace mpcgen::sim {

std::vector<double> nice_ticks(double lo, double hi, int target_count) {
  std::vector<double> ticks;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

namespace {

constexpr Colour kBlack{0, 0, 0}, kGrid{225, 225, 225}, kGreyText{60, 60, 60};

std::string format_tick(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void pad(double fraction) {
    if (!(hi >= lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
    const double p = (hi - lo) * fraction;
    lo -= p, hi += p;
  }
  double span() const { return hi - lo; }
};

}  // namespace

RasterCanvas render(const LinePlot& plot) {
  RasterCanvas canvas(plot.width, plot.height);
  const int left = 90, right = plot.width - 25, top = 50, bottom = plot.height - 65;
  const int w = right - left, h = bottom - top;

  Range xr, yr;
  for (const PlotSeries& s : plot.series) {
    for (double v : s.x) xr.add(v);
    for (double v : s.y) yr.add(v);
  }
  xr.pad(0.03);
  yr.pad(0.06);
  if (plot.equal_aspect) {  // the same metres per pixel on both axes: the road keeps its shape
    const double scale = std::max(xr.span() / w, yr.span() / h);
    const double cx = 0.5 * (xr.lo + xr.hi), cy = 0.5 * (yr.lo + yr.hi);
    xr.lo = cx - 0.5 * scale * w, xr.hi = cx + 0.5 * scale * w;
    yr.lo = cy - 0.5 * scale * h, yr.hi = cy + 0.5 * scale * h;
  }
  auto px = [&](double x) { return left + (x - xr.lo) / xr.span() * w; };
  auto py = [&](double y) { return bottom - (y - yr.lo) / yr.span() * h; };

  const std::vector<double> xt = nice_ticks(xr.lo, xr.hi, 8), yt = nice_ticks(yr.lo, yr.hi, 6);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double t : xt) {
    const int x = static_cast<int>(std::lround(px(t)));
    canvas.line(x, top, x, bottom, kGrid);
    canvas.line(x, bottom, x, bottom + 5, kBlack);
    const std::string label = format_tick(t, xstep);
    canvas.text(x - RasterCanvas::text_width(label) / 2, bottom + 10, label, kGreyText);
  }
  for (double t : yt) {
    const int y = static_cast<int>(std::lround(py(t)));
    canvas.line(left, y, right, y, kGrid);
    canvas.line(left - 5, y, left, y, kBlack);
    const std::string label = format_tick(t, ystep);
    canvas.text(left - 10 - RasterCanvas::text_width(label), y - 3, label, kGreyText);
  }

  for (const PlotSeries& s : plot.series) {
    for (std::size_t i = 1; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i - 1] + s.y[i - 1] + s.x[i] + s.y[i])) continue;
      canvas.line(px(s.x[i - 1]), py(s.y[i - 1]), px(s.x[i]), py(s.y[i]), s.colour, s.thickness, s.dash);
    }
  }

  // Frame, title, axis labels.
  canvas.line(left, top, right, top, kBlack);
  canvas.line(left, bottom, right, bottom, kBlack);
  canvas.line(left, top, left, bottom, kBlack);
  canvas.line(right, top, right, bottom, kBlack);
  canvas.text((left + right - RasterCanvas::text_width(plot.title, 2)) / 2, 15, plot.title, kBlack, 2);
  canvas.text((left + right - RasterCanvas::text_width(plot.x_label, 2)) / 2, bottom + 32, plot.x_label, kBlack, 2);
  canvas.text_vertical(12, (top + bottom + RasterCanvas::text_width(plot.y_label, 2)) / 2, plot.y_label, kBlack, 2);

  // Legend in the top-right corner of the plot area.
  int rows = 0;
  std::size_t longest = 0;
  for (const PlotSeries& s : plot.series)
    if (!s.label.empty()) ++rows, longest = std::max(longest, s.label.size());
  if (rows > 0) {
    const int box_w = 50 + RasterCanvas::text_width(std::string(longest, 'X')), box_h = 10 + 16 * rows;
    const int x0 = right - box_w - 10, y0 = top + 10;
    canvas.fill_rect(x0, y0, x0 + box_w, y0 + box_h, {255, 255, 255});
    canvas.line(x0, y0, x0 + box_w, y0, kBlack);
    canvas.line(x0, y0 + box_h, x0 + box_w, y0 + box_h, kBlack);
    canvas.line(x0, y0, x0, y0 + box_h, kBlack);
    canvas.line(x0 + box_w, y0, x0 + box_w, y0 + box_h, kBlack);
    int row = 0;
    for (const PlotSeries& s : plot.series) {
      if (s.label.empty()) continue;
      const int y = y0 + 12 + 16 * row++;
      canvas.line(x0 + 8, y, x0 + 38, y, s.colour, s.thickness, s.dash > 0 ? std::min(s.dash, 6) : 0);
      canvas.text(x0 + 45, y - 3, s.label, kBlack);
    }
  }
  return canvas;
}

void write_plot_png(const std::string& file, const LinePlot& plot) {
  const RasterCanvas canvas = render(plot);
  write_png(file, canvas.width(), canvas.height(), canvas.rgb());
}

}  // namespace mpcgen::sim
