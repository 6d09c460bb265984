// Internal: the drawing of a LinePlot on any cairo surface (image, SVG, PDF), in pixel units
// with the origin at the top-left corner.
#pragma once

#include <cairo.h>

#include "mpcgen/sim/report/line_plot.h"

namespace mpcgen::sim {

void draw_line_plot(cairo_t* cr, const LinePlot& plot);

}  // namespace mpcgen::sim
