// `mpcsim merge --plot`: one indicator of the job lines against a swept key, one series per
// combination of the --by values, as a LinePlot.
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/report/line_plot.h"
#include "mpcgen/sim/sweep/sweep_merge.h"

namespace mpcgen::sim::sweep {

struct SweepPlotRequest {
  std::string x;  // a field that is a number on every line (a swept key: speed, offset, ...)
  // A number field: the median over the runs with at least one control step (as in the table);
  // a true/false field (failure, completed, ...): the fraction of runs where it is true.
  std::string y;
  std::vector<std::string> by;  // one series per combination of their values; x is left out
};

// At most this many series: more would not fit the legend.
constexpr std::size_t kMaxSweepPlotSeries = 12;

// The points of a series are its x values in increasing order. Throws MergeError
// "FILE:LINE: error: --x: ..." (or --y, --by) naming the field, for a field a line lacks, a value
// of the wrong kind, and too many series.
LinePlot sweep_plot(const std::vector<LinesFile>& inputs, const SweepPlotRequest& request);

}  // namespace mpcgen::sim::sweep
