#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "line_plot_drawing.h"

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

constexpr Colour kBlack{0, 0, 0}, kGrid{225, 225, 225}, kGreyText{60, 60, 60}, kWhite{255, 255, 255};
constexpr double kTickFont = 12, kLabelFont = 14, kTitleFont = 16, kLegendFont = 12;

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

void set_colour(cairo_t* cr, Colour c) { cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0); }

void set_font(cairo_t* cr, double size, bool bold = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// Text anchored at (x, y): `align_x` 0 left, 0.5 centre, 1 right; `y` is the middle of the
// font's capital letters, so numbers line up with their ticks.
void text(cairo_t* cr, double x, double y, const std::string& s, double align_x, Colour c) {
  cairo_text_extents_t cap;
  cairo_text_extents(cr, "0", &cap);
  cairo_move_to(cr, x - align_x * text_width(cr, s), y - 0.5 * cap.y_bearing);
  set_colour(cr, c);
  cairo_show_text(cr, s.c_str());
}

// A crisp 1-pixel line between pixel centres.
void hairline(cairo_t* cr, double x0, double y0, double x1, double y1, Colour c) {
  set_colour(cr, c);
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, x0 + 0.5, y0 + 0.5);
  cairo_line_to(cr, x1 + 0.5, y1 + 0.5);
  cairo_stroke(cr);
}

void set_stroke(cairo_t* cr, const PlotSeries& s, int dash) {
  set_colour(cr, s.colour);
  cairo_set_line_width(cr, std::max(1, s.thickness));
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  const double on_off[2] = {static_cast<double>(dash), static_cast<double>(dash)};
  cairo_set_dash(cr, on_off, dash > 0 ? 2 : 0, 0.0);
}

}  // namespace

void draw_line_plot(cairo_t* cr, const LinePlot& plot) {
  const int left = 90, right = plot.width - 25, top = 50, bottom = plot.height - 65;
  const int w = right - left, h = bottom - top;

  // Fixed font options: the result does not depend on the desktop's font configuration.
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);

  set_colour(cr, kWhite);
  cairo_paint(cr);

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
  set_font(cr, kTickFont);
  for (double t : xt) {
    const double x = std::round(px(t));
    hairline(cr, x, top, x, bottom, kGrid);
    hairline(cr, x, bottom, x, bottom + 5, kBlack);
    text(cr, x + 0.5, bottom + 16, format_tick(t, xstep), 0.5, kGreyText);
  }
  for (double t : yt) {
    const double y = std::round(py(t));
    hairline(cr, left, y, right, y, kGrid);
    hairline(cr, left - 5, y, left, y, kBlack);
    text(cr, left - 9, y + 0.5, format_tick(t, ystep), 1.0, kGreyText);
  }

  // The series, clipped to the plot area; a non-finite point breaks the line.
  cairo_save(cr);
  cairo_rectangle(cr, left + 1, top + 1, w - 1, h - 1);
  cairo_clip(cr);
  for (const PlotSeries& s : plot.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    set_stroke(cr, s, s.dash);
    bool open = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        open = false;
        continue;
      }
      if (open) cairo_line_to(cr, px(s.x[i]), py(s.y[i]));
      else cairo_move_to(cr, px(s.x[i]), py(s.y[i]));
      open = true;
    }
    cairo_stroke(cr);
    if (s.marker > 0) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        cairo_new_sub_path(cr);
        cairo_arc(cr, px(s.x[i]), py(s.y[i]), 0.5 * s.marker, 0.0, 2.0 * M_PI);
      }
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);

  // Frame, title, axis labels.
  set_colour(cr, kBlack);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left + 0.5, top + 0.5, w, h);
  cairo_stroke(cr);
  set_font(cr, kTitleFont, true);
  text(cr, 0.5 * (left + right), 25, plot.title, 0.5, kBlack);
  set_font(cr, kLabelFont);
  text(cr, 0.5 * (left + right), bottom + 42, plot.x_label, 0.5, kBlack);
  cairo_save(cr);
  cairo_translate(cr, 22, 0.5 * (top + bottom));
  cairo_rotate(cr, -0.5 * M_PI);  // reads upwards
  text(cr, 0, 0, plot.y_label, 0.5, kBlack);
  cairo_restore(cr);

  // Legend in the top-right corner of the plot area.
  set_font(cr, kLegendFont);
  int rows = 0;
  double longest = 0.0;
  for (const PlotSeries& s : plot.series)
    if (!s.label.empty()) ++rows, longest = std::max(longest, text_width(cr, s.label));
  if (rows > 0) {
    const double row_height = 18, box_w = std::ceil(55 + longest), box_h = 8 + row_height * rows;
    const double x0 = right - box_w - 10, y0 = top + 10;
    cairo_rectangle(cr, x0 + 0.5, y0 + 0.5, box_w, box_h);
    set_colour(cr, kWhite);
    cairo_fill_preserve(cr);
    set_colour(cr, kBlack);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    int row = 0;
    for (const PlotSeries& s : plot.series) {
      if (s.label.empty()) continue;
      const double y = y0 + 4 + row_height * (row++ + 0.5);
      set_stroke(cr, s, s.dash > 0 ? std::min(s.dash, 6) : 0);
      cairo_move_to(cr, x0 + 8, y);
      cairo_line_to(cr, x0 + 40, y);
      cairo_stroke(cr);
      if (s.marker > 0) {
        cairo_arc(cr, x0 + 24, y, 0.5 * s.marker, 0.0, 2.0 * M_PI);
        cairo_fill(cr);
      }
      cairo_set_dash(cr, nullptr, 0, 0.0);
      text(cr, x0 + 47, y, s.label, 0.0, kBlack);
    }
  }
}

}  // namespace mpcgen::sim
