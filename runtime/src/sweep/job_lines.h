// The job lines of `mpcsim sweep` as `mpcsim merge` reads them (merge's table and its --plot):
// one JSON object per line, each with the fields merge reads, of their types.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include "mpcgen/sim/sweep/sweep_merge.h"

namespace mpcgen::sim::sweep {

struct JobLine {
  nlohmann::json value;
  std::string file;
  std::size_t line;
  std::string sweep;
  std::size_t job, jobs;
};

// Every non-blank line of the inputs, sorted by sweep, then job; a MergeError at the line for a
// malformed one, and "no job lines to <purpose>" when there is none.
std::vector<JobLine> read_job_lines(const std::vector<LinesFile>& inputs, const std::string& purpose);

// A field's value as a table cell or a series name ("%g" for numbers).
std::string value_text(const nlohmann::json& v);

}  // namespace mpcgen::sim::sweep
