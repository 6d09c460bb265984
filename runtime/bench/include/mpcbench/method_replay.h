// Both QP methods on one recorded run: the Inputs a condensed solver solved in its closed loop,
// replayed step by step through it and through its stage-wise twin (the same description with
// solver.method: riccati_interior_point), each step timed and its plan kept. The horizon sweep
// (horizon_sweep.h) and the axis tracker's cold starts (axis_methods.h) report these rows.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mpcbench/bench_driver.h"
#include "mpcbench/report.h"
#include "mpcbench/twin_input.h"

namespace mpcbench {

struct MethodRow {
  std::string variant;
  std::string method;          // "condensed active set" / "Riccati interior point", and how it starts
  int horizon = 0;
  int steps = 0;               // steps replayed
  int not_optimal = 0;
  Stats step_us;               // solve() per step: each step's fastest of the passes
  Stats iterations;            // active-set changes / interior-point iterations per step
  std::size_t workspace_bytes = 0;
  int warm_solves = -1;        // stage-wise: steps solved by the warm start's active-set solve (-1: condensed)
  int active_set_solves = -1;  // stage-wise: steps answered by an active set's solution, the warm start's
                               // or the polish's (the rest: the interior point's iterate; -1: condensed)
  Stats warm_rounds;           // stage-wise: active sets the warm start tried per step
  double max_input_difference = 0;      // largest |u_i - u_i of the condensed plan| over the steps
  double max_objective_difference = 0;  // largest |J - J of the condensed plan| / (1 + |J|) over the steps
};

// What a replay solved, step by step: the plans u_0 .. u_{Hp-1} and the objectives (Info::objective).
struct Replayed {
  std::vector<std::vector<double>> plans;
  std::vector<double> objectives;
};

// How each replayed step starts: warm as the description has it (kDescription), the stage-wise
// method without its warm start (kNoWarmStart), with the last active set moved one stage on
// (kShifted), or from a reset workspace before every step (kReset: mpcbench's cold solve).
enum class Start { kDescription, kNoWarmStart, kShifted, kReset };

// Replays `inputs` through solver T in their order, `passes` times from a reset workspace; each
// step keeps its fastest time. `solved` receives each step's plan and objective (first pass).
template <class T, class Input>
MethodRow replay(const std::vector<Input>& inputs, int passes, Replayed& solved, Start start = Start::kDescription) {
  auto in = std::make_unique<typename T::Input>();
  auto ws = std::make_unique<typename T::Workspace>();
  auto sol = std::make_unique<typename T::Solution>();
  typename T::Info info{};
  typename T::Settings settings = T::default_settings();
  if (start == Start::kNoWarmStart) settings.warm_start = false;
  if (start == Start::kShifted) settings.warm_start = settings.shift_warm_start = true;
  std::vector<double> best(inputs.size(), 1e300), iterations(inputs.size(), 0), warm_rounds(inputs.size(), 0);
  int warm_solves = 0, active_set_solves = 0;
  solved.plans.assign(inputs.size(), {});
  solved.objectives.assign(inputs.size(), 0.0);
  MethodRow row;
  for (int pass = 0; pass < passes; ++pass) {
    *ws = typename T::Workspace{};
    T::reset(*ws);
    int not_optimal = 0;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      copy_twin_input(inputs[k], *in);  // the two methods of one description take the same Input
      if (start == Start::kReset) T::reset(*ws);  // (outside the timed call, as mpcbench's cold solves)
      const auto begin = Clock::now();
      const auto status = T::solve(*in, settings, *ws, *sol, info);
      const auto end = Clock::now();
      best[k] = std::min(best[k], micros(begin, end));
      not_optimal += status != T::Status::kOptimal;
      iterations[k] = info.iterations;
      if constexpr (T::kStagewiseMethod) {
        warm_rounds[k] = ws->ocp_result.warm_rounds;
        if (pass == 0) {
          warm_solves += ws->ocp_result.warm;
          active_set_solves += ws->ocp_result.warm || ws->ocp_result.polished;
        }
      }
      if (pass == 0) {
        for (int i = 0; i < T::kHorizon; ++i)
          for (int q = 0; q < T::kNumInputs; ++q) solved.plans[k].push_back(static_cast<double>(sol->u[i][q]));
        solved.objectives[k] = static_cast<double>(info.objective);
      }
    }
    row.not_optimal = not_optimal;
  }
  row.variant = T::kName;
  row.method = T::kStagewiseMethod ? "Riccati interior point" : "condensed active set";
  if (T::kStagewiseMethod && start == Start::kNoWarmStart) row.method += ", no warm start";
  if (T::kStagewiseMethod && start == Start::kShifted) row.method += ", shifted warm start";
  if (start == Start::kReset) row.method += ", cold (reset every step)";
  row.horizon = T::kHorizon;
  row.steps = static_cast<int>(inputs.size());
  row.step_us = compute_stats(best);
  row.iterations = compute_stats(iterations);
  if constexpr (T::kStagewiseMethod) {
    row.warm_solves = warm_solves;
    row.active_set_solves = active_set_solves;
    row.warm_rounds = compute_stats(warm_rounds);
  }
  row.workspace_bytes = sizeof(typename T::Workspace);
  return row;
}

// row.max_input_difference and max_objective_difference of `solved` against `reference`.
inline void compare_with(const Replayed& reference, const Replayed& solved, MethodRow& row) {
  for (std::size_t k = 0; k < reference.plans.size() && k < solved.plans.size(); ++k) {
    for (std::size_t v = 0; v < reference.plans[k].size() && v < solved.plans[k].size(); ++v)
      row.max_input_difference = std::max(row.max_input_difference, std::fabs(reference.plans[k][v] - solved.plans[k][v]));
    const double j = reference.objectives[k];
    row.max_objective_difference = std::max(row.max_objective_difference, std::fabs(solved.objectives[k] - j) / (1.0 + std::fabs(j)));
  }
}

// The rows as a markdown table under "# command" (what each column means: docs/benchmarks.md).
std::string method_rows_markdown(const std::vector<MethodRow>& rows, const std::string& command);

}  // namespace mpcbench
