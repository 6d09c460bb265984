// `mpcsim merge`: gathers job lines (from one or several sweeps, in any order and any number of
// files) into one table, grouped by chosen keys: completion counts and medians of the indicators.
// It checks that each sweep's jobs are all there exactly once, which is how a job that crashed
// under GNU parallel or Slurm (and so wrote no line) shows up.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpcgen::sim::sweep {

// "FILE:LINE: error: WHAT" (LINE 0: the file as a whole).
class MergeError : public std::runtime_error {
 public:
  MergeError(const std::string& file, std::size_t line, const std::string& what);
};

struct LinesFile {
  std::string file;  // names the source in errors
  std::string text;  // one JSON object per line; blank lines are skipped
};

struct GroupRow {
  std::vector<std::string> key_values;  // one per MergedTable::keys
  int runs = 0;
  int ok = 0;          // no failure: completed, stayed on the road, ended on the centre line
  int completed = 0;   // reached the end of the road in time
  int left_road = 0;
  int measured = 0;    // runs with at least one control step: the medians are over these
  // Medians over the measured runs (NaN when there is none); the solve time is each run's
  // median controller step.
  double zmax_cm = 0.0, dz_cm = 0.0, udev_deg = 0.0, tsol_median_us = 0.0;
};

struct MergedTable {
  std::vector<std::string> keys;   // the group keys
  std::vector<GroupRow> rows;      // in the order the groups first appear, lines sorted by sweep and job
  std::size_t lines = 0;
  std::vector<std::string> sweeps;  // "NAME: K of N jobs" per sweep
  std::vector<std::size_t> missing_jobs_total;  // per sweep, how many jobs have no line
};

// Median of the values (mean of the two middle ones for an even count; NaN for none).
double median(std::vector<double> values);

// `by` empty: group by the run keys whose values differ between the lines (and by sweep when
// there are several). Throws MergeError for a malformed line, a duplicated job, a `by` key a line
// lacks, and, unless `allow_missing`, a sweep with jobs that wrote no line.
MergedTable merge_lines(const std::vector<LinesFile>& inputs, const std::vector<std::string>& by, bool allow_missing);

std::string merged_markdown(const MergedTable& table, const std::string& command);
std::string merged_csv(const MergedTable& table);

}  // namespace mpcgen::sim::sweep
