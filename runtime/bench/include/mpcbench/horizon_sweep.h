// The horizon sweep of docs/benchmarks.md (mpcbench --horizon-sweep): the dynamic coupled MPC
// (examples/thesis/dyn_coupled_hp25.yaml) at Hp = 25, 50, 100 and 200, each horizon's thesis-corner
// closed loop recorded once with the condensed solver and replayed, step by step, through both
// QP methods (the condensed dual active-set method, warm-started as in the loop, and the
// stage-wise Riccati interior-point method of examples/long_horizon/).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mpcbench/report.h"

namespace mpcbench {

struct HorizonSweepRow {
  std::string variant;
  std::string method;          // "condensed active set" / "Riccati interior point"
  int horizon = 0;
  int steps = 0;               // closed-loop steps replayed
  int not_optimal = 0;
  Stats step_us;               // solve() per step: each step's fastest of the passes
  Stats iterations;            // active-set changes / interior-point iterations per step
  std::size_t workspace_bytes = 0;
  int warm_solves = -1;        // stage-wise: steps solved by the warm start's active-set solve (-1: condensed)
  Stats warm_rounds;           // stage-wise: active sets the warm start tried per step
  double max_input_difference = 0;  // largest |u_i - u_i of the condensed method| over the plans (0 for it)
};

// passes >= 1: the closed loop is replayed that many times and each step keeps its fastest time.
// max_time > 0 shortens the closed loops; only_horizon > 0 runs that horizon alone. Rows per
// horizon: the condensed method, then the stage-wise one warm-started as described, without a
// warm start, and with the shifted warm start. Throws std::runtime_error when this build lacks
// the solvers or has no such horizon.
std::vector<HorizonSweepRow> run_horizon_sweep(int passes, double max_time, int only_horizon = 0);
std::string horizon_sweep_markdown(const std::vector<HorizonSweepRow>& rows, const std::string& command);

}  // namespace mpcbench
