// The axis tracker's cold starts with both QP methods (mpcbench --axis-methods, docs/benchmarks.md):
// the point-to-point moves of examples/tracker/axis_jerk_hp40.yaml recorded once with the condensed
// solver and replayed, step by step, through it and through its stage-wise twin (the same
// description with solver.method: riccati_interior_point), each warm-started as described and
// cold (a reset workspace before every step).
#pragma once

#include <vector>

#include "mpcbench/method_replay.h"

namespace mpcbench {

// passes >= 1: each step keeps its fastest time of that many replays; max_time > 0 shortens the
// moves. Rows: the condensed method warm and cold, then the stage-wise one warm and cold (each
// row's plans compared with the condensed warm plans). Throws std::runtime_error when this build
// lacks the solvers.
std::vector<MethodRow> run_axis_methods(int passes, double max_time);

}  // namespace mpcbench
