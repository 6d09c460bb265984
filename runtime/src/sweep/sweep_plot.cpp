#include "mpcgen/sim/sweep/sweep_plot.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>

#include "job_lines.h"

namespace mpcgen::sim::sweep {

namespace {

using Json = nlohmann::json;

using Line = JobLine;

bool is_plain_number(const Json& v) { return v.is_number() && !v.is_boolean(); }

// The fields of a line a plot can show on its y axis, for the error of a misspelt --y.
std::string plottable_fields(const Json& line) {
  std::string names;
  for (const auto& [k, v] : line.items())
    if ((is_plain_number(v) || v.is_boolean()) && k != "job" && k != "jobs") names += (names.empty() ? "" : ", ") + k;
  return names;
}

const Json& field(const Line& l, const std::string& flag, const std::string& key) {
  const auto it = l.value.find(key);
  if (it == l.value.end()) {
    std::string what = flag + ": the line has no field '" + key + "'";
    if (flag != "--by") what += " (its number and true/false fields: " + plottable_fields(l.value) + ")";
    throw MergeError(l.file, l.line, what);
  }
  return *it;
}

constexpr Colour kPalette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},   {214, 39, 40},
                               {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127},
                               {188, 189, 34},  {23, 190, 207}};

struct Samples {
  std::vector<double> values;  // numbers of the measured runs, or 1/0 per run for true/false
};

}  // namespace

LinePlot sweep_plot(const std::vector<LinesFile>& inputs, const SweepPlotRequest& request) {
  const std::vector<Line> lines = read_job_lines(inputs, "plot");
  std::vector<std::string> by;
  for (const std::string& k : request.by)
    if (k != request.x) by.push_back(k);
  if (request.y == request.x) throw MergeError(lines.front().file, 0, "--y: '" + request.y + "' is also the --x field");

  const bool fraction = field(lines.front(), "--y", request.y).is_boolean();
  std::map<std::vector<std::string>, std::size_t> series_of;
  std::vector<std::vector<std::string>> series_keys;
  std::vector<std::map<double, Samples>> points;
  for (const Line& l : lines) {
    const Json& x = field(l, "--x", request.x);
    if (!is_plain_number(x))
      throw MergeError(l.file, l.line, "--x: '" + request.x + "' is not a number here (it is " + x.dump() + ")");
    const Json& y = field(l, "--y", request.y);
    if (fraction ? !y.is_boolean() : !is_plain_number(y))
      throw MergeError(l.file, l.line,
                       "--y: '" + request.y + "' is " + y.dump() + " here, " +
                           (fraction ? "true/false on " : "a number on ") + lines.front().file + ":" +
                           std::to_string(lines.front().line) + " (it must be one kind on every line)");
    std::vector<std::string> key;
    for (const std::string& k : by) {
      const Json& v = field(l, "--by", k);
      if (v.is_structured()) throw MergeError(l.file, l.line, "--by: '" + k + "' is not a single value");
      key.push_back(value_text(v));
    }
    auto [it, added] = series_of.emplace(key, series_keys.size());
    if (added) {
      if (series_keys.size() == kMaxSweepPlotSeries)
        throw MergeError(l.file, l.line,
                         "--by: more than " + std::to_string(kMaxSweepPlotSeries) +
                             " series (combinations of the --by values): plot fewer --by fields or fewer lines");
      series_keys.push_back(key);
      points.emplace_back();
    }
    Samples& s = points[it->second][x.get<double>()];
    if (fraction) s.values.push_back(y.get<bool>() ? 1.0 : 0.0);
    else if (l.value.value("steps", 1L) > 0) s.values.push_back(y.get<double>());
  }

  LinePlot plot;
  plot.title = request.y + " against " + request.x;
  plot.x_label = request.x;
  plot.y_label = request.y + (fraction ? " (fraction of runs)" : " (median of runs)");
  const std::size_t palette = sizeof kPalette / sizeof kPalette[0];
  for (std::size_t s = 0; s < series_keys.size(); ++s) {
    PlotSeries series;
    for (std::size_t k = 0; k < by.size(); ++k) series.label += (k ? ", " : "") + series_keys[s][k];
    series.colour = kPalette[s % palette];
    series.dash = s < palette ? 0 : 8;
    series.thickness = 2;
    series.marker = 7;
    for (const auto& [x, samples] : points[s]) {
      series.x.push_back(x);
      double y = median(samples.values);  // NaN without a measured run: no point there
      if (fraction) {
        y = 0.0;
        for (double v : samples.values) y += v;
        y /= static_cast<double>(samples.values.size());
      }
      series.y.push_back(y);
    }
    plot.series.push_back(std::move(series));
  }
  return plot;
}

}  // namespace mpcgen::sim::sweep
