// The per-step CSV log of a closed-loop run (one row per controller period) and the indicator row.
#pragma once

#include <ostream>
#include <string>

#include "mpcgen/sim/closed_loop.h"

namespace mpcgen::sim {

void write_run_log_csv(std::ostream& out, const RunResult& run);
void write_run_log_csv(const std::string& file, const RunResult& run);  // throws on I/O failure

// "controller plant strategy profile | dz zmax Tsol(mean/median/p99/max) udev iter status".
std::string indicator_table_header();
std::string indicator_table_row(const RunResult& run);

}  // namespace mpcgen::sim
