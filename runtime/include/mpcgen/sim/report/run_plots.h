// The thesis's figures for one closed-loop run: the road with its edges and the driven
// trajectory (fig. 6.3.1 / 6.6.1), speed and reference against distance, and steering and
// reference against distance (figs. 7.1.1, 7.1.2).
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/report/line_plot.h"

namespace mpcgen::sim {

LinePlot path_plot(const Path& path, const RunResult& run);
LinePlot speed_plot(const RunResult& run);
LinePlot steering_plot(const RunResult& run);

// Writes PREFIX_path.png, PREFIX_speed.png, PREFIX_steering.png; returns the file names.
std::vector<std::string> write_run_plots(const std::string& prefix, const Path& path, const RunResult& run);

}  // namespace mpcgen::sim
