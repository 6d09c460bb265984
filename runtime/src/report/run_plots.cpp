#include "mpcgen/sim/report/run_plots.h"

#include <cmath>

namespace mpcgen::sim {

namespace {

constexpr Colour kVehicle{0, 90, 200}, kReference{210, 40, 40}, kRoad{0, 0, 0}, kCentre{120, 120, 120};

std::vector<double> column(const RunResult& run, double StepRecord::*field, double scale = 1.0) {
  std::vector<double> out;
  out.reserve(run.log.size());
  for (const StepRecord& r : run.log) out.push_back(r.*field * scale);
  return out;
}

std::string subtitle(const RunResult& run) {
  return run.controller + ", " + run.plant + ", " + run.strategy + ", " + run.profile;
}

}  // namespace

LinePlot path_plot(const Path& path, const RunResult& run) {
  PlotSeries centre{"centre line", {}, {}, kCentre, 1, 8};
  PlotSeries left{"road edge", {}, {}, kRoad, 2, 0}, right{"", {}, {}, kRoad, 2, 0};
  for (const Waypoint& w : path.waypoints()) {
    const double nx = -std::sin(w.heading), ny = std::cos(w.heading);
    centre.x.push_back(w.x);
    centre.y.push_back(w.y);
    left.x.push_back(w.x + w.width_left * nx);
    left.y.push_back(w.y + w.width_left * ny);
    right.x.push_back(w.x - w.width_right * nx);
    right.y.push_back(w.y - w.width_right * ny);
  }
  LinePlot plot;
  plot.title = "Path: " + subtitle(run);
  plot.x_label = "x [m]";
  plot.y_label = "y [m]";
  plot.equal_aspect = true;
  plot.series = {left, right, centre, {"vehicle", column(run, &StepRecord::X), column(run, &StepRecord::Y), kVehicle, 2, 0}};
  return plot;
}

LinePlot speed_plot(const RunResult& run) {
  LinePlot plot;
  plot.title = "Speed: " + subtitle(run);
  plot.x_label = "Distance [m]";
  plot.y_label = "Speed [m/s]";
  const std::vector<double> s = column(run, &StepRecord::s);
  plot.series = {{"vehicle speed", s, column(run, &StepRecord::vx), kVehicle, 2, 0},
                 {"speed reference", s, column(run, &StepRecord::v_ref), kReference, 2, 10}};
  return plot;
}

LinePlot steering_plot(const RunResult& run) {
  LinePlot plot;
  plot.title = "Steering: " + subtitle(run);
  plot.x_label = "Distance [m]";
  plot.y_label = "Steering angle [deg]";
  const std::vector<double> s = column(run, &StepRecord::s);
  const double deg = 180.0 / M_PI;
  plot.series = {{"control input", s, column(run, &StepRecord::delta, deg), kVehicle, 2, 0},
                 {"reference input", s, column(run, &StepRecord::delta_ref, deg), kReference, 2, 10}};
  return plot;
}

std::vector<std::string> write_run_plots(const std::string& prefix, const Path& path, const RunResult& run) {
  const std::vector<std::string> files{prefix + "_path.png", prefix + "_speed.png", prefix + "_steering.png"};
  write_plot_png(files[0], path_plot(path, run));
  write_plot_png(files[1], speed_plot(run));
  write_plot_png(files[2], steering_plot(run));
  return files;
}

}  // namespace mpcgen::sim
