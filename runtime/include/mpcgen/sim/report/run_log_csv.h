// The per-step CSV log of a closed-loop run (one row per controller period) and the indicator row.
#pragma once

#include <ostream>
#include <string>

#include "mpcgen/sim/control/closed_loop.h"

namespace mpcgen::sim {

void write_run_log_csv(std::ostream& out, const RunResult& run);
void write_run_log_csv(const std::string& file, const RunResult& run);  // throws on I/O failure

// "controller plant strategy profile | dz zmax Tsol(mean/median/p99/max) udev iter status".
std::string indicator_table_header();
std::string indicator_table_row(const RunResult& run);
// The row's last column: "ok", or "FAIL(left road unfinished no re-entry)" with the reasons that
// apply, followed by " nonoptimal=N" when N solves were not optimal.
std::string indicator_verdict(const Indicators& indicators);

}  // namespace mpcgen::sim
