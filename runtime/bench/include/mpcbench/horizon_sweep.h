// The horizon sweep of docs/benchmarks.md (mpcbench --horizon-sweep): the dynamic coupled MPC
// (examples/thesis/dyn_coupled_hp25.yaml) at Hp = 25, 50, 100 and 200, each horizon's thesis-corner
// closed loop recorded once with the condensed solver and replayed, step by step, through both
// QP methods (the condensed dual active-set method, warm-started as in the loop, and the
// stage-wise Riccati interior-point method of examples/long_horizon/).
#pragma once

#include <string>
#include <vector>

#include "mpcbench/method_replay.h"

namespace mpcbench {

// passes >= 1: the closed loop is replayed that many times and each step keeps its fastest time.
// max_time > 0 shortens the closed loops; only_horizon > 0 runs that horizon alone. Rows per
// horizon: the condensed method, then the stage-wise one warm-started as described, without a
// warm start, and with the shifted warm start. Throws std::runtime_error when this build lacks
// the solvers or has no such horizon.
std::vector<MethodRow> run_horizon_sweep(int passes, double max_time, int only_horizon = 0);
// method_rows_markdown's table, then each method's growth in step median and workspace from
// Hp = 25 to 100 and from 100 to 200.
std::string horizon_sweep_markdown(const std::vector<MethodRow>& rows, const std::string& command);

}  // namespace mpcbench
