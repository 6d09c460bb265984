#include "mpcbench/horizon_sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "mpcbench/bench_driver.h"
#include "mpcbench/twin_input.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/thesis/thesis_runs.h"

#if __has_include("dyn_coupled_hp200_ipm.h")
#include "dyn_coupled_hp100.h"
#include "dyn_coupled_hp100_ipm.h"
#include "dyn_coupled_hp200.h"
#include "dyn_coupled_hp200_ipm.h"
#include "dyn_coupled_hp25.h"
#include "dyn_coupled_hp25_ipm.h"
#include "dyn_coupled_hp50.h"
#include "dyn_coupled_hp50_ipm.h"
#define MPCBENCH_HAS_HORIZON_SWEEP 1
#endif

namespace mpcbench {

#ifdef MPCBENCH_HAS_HORIZON_SWEEP
namespace {

const mpcgen::sim::ThesisRun& dyn_coupled_corner_run() {
  for (const auto& run : mpcgen::sim::thesis_runs())
    if (run.variant == "dyn_coupled_hp25" && run.table != "6.5.1" && run.table != "7.3.1" && run.table != "7.4.1") return run;
  throw std::runtime_error("no thesis corner run of dyn_coupled_hp25");
}

// Replays `inputs` through solver T in closed-loop order (warm start as the loop had it), `passes`
// times from a reset workspace; each step keeps its fastest time. plans[k] receives step k's plan.
// `start` selects the stage-wise warm start: the description's (kDescription), none (kCold), or
// the last active set moved one stage on (kShifted).
enum class Start { kDescription, kCold, kShifted };

template <class T, class Input>
HorizonSweepRow replay(const std::vector<Input>& inputs, int passes, std::vector<std::vector<double>>& plans,
                       Start start = Start::kDescription) {
  auto in = std::make_unique<typename T::Input>();
  auto ws = std::make_unique<typename T::Workspace>();
  auto sol = std::make_unique<typename T::Solution>();
  typename T::Info info{};
  typename T::Settings settings = T::default_settings();
  if (start == Start::kCold) settings.warm_start = false;
  if (start == Start::kShifted) settings.warm_start = settings.shift_warm_start = true;
  std::vector<double> best(inputs.size(), 1e300), iterations(inputs.size(), 0), warm_rounds(inputs.size(), 0);
  int warm_solves = 0;
  plans.assign(inputs.size(), {});
  HorizonSweepRow row;
  for (int pass = 0; pass < passes; ++pass) {
    *ws = typename T::Workspace{};
    T::reset(*ws);
    int not_optimal = 0;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      copy_twin_input(inputs[k], *in);  // the two methods of one horizon take the same Input
      const auto start = Clock::now();
      const auto status = T::solve(*in, settings, *ws, *sol, info);
      const auto end = Clock::now();
      best[k] = std::min(best[k], micros(start, end));
      not_optimal += status != T::Status::kOptimal;
      iterations[k] = info.iterations;
      if constexpr (T::kStagewiseMethod) {
        warm_rounds[k] = ws->ocp_result.warm_rounds;
        if (pass == 0) warm_solves += ws->ocp_result.warm;
      }
      if (pass == 0) {
        for (int i = 0; i < T::kHorizon; ++i)
          for (int q = 0; q < T::kNumInputs; ++q) plans[k].push_back(static_cast<double>(sol->u[i][q]));
      }
    }
    row.not_optimal = not_optimal;
  }
  row.variant = T::kName;
  row.method = T::kStagewiseMethod ? "Riccati interior point" : "condensed active set";
  if (T::kStagewiseMethod && start == Start::kCold) row.method += ", no warm start";
  if (T::kStagewiseMethod && start == Start::kShifted) row.method += ", shifted warm start";
  row.horizon = T::kHorizon;
  row.steps = static_cast<int>(inputs.size());
  row.step_us = compute_stats(best);
  row.iterations = compute_stats(iterations);
  if constexpr (T::kStagewiseMethod) {
    row.warm_solves = warm_solves;
    row.warm_rounds = compute_stats(warm_rounds);
  }
  row.workspace_bytes = sizeof(typename T::Workspace);
  return row;
}

template <class Condensed, class Stagewise>
void sweep_horizon(int passes, double max_time, std::vector<HorizonSweepRow>& rows) {
  static_assert(Condensed::kHorizon == Stagewise::kHorizon, "one horizon per pair");
  const auto inputs = record_closed_loop<Condensed>(Condensed::kName, dyn_coupled_corner_run(), mpcgen::sim::make_thesis_corner(),
                                                    {}, max_time);
  std::vector<std::vector<double>> condensed_plans, stagewise_plans;
  rows.push_back(replay<Condensed>(inputs, passes, condensed_plans));
  // The stage-wise method as described (its warm start), without a warm start, and shifted.
  for (const Start start : {Start::kDescription, Start::kCold, Start::kShifted}) {
    HorizonSweepRow stagewise = replay<Stagewise>(inputs, passes, stagewise_plans, start);
    for (std::size_t k = 0; k < inputs.size(); ++k)
      for (std::size_t v = 0; v < condensed_plans[k].size(); ++v)
        stagewise.max_input_difference = std::max(stagewise.max_input_difference, std::fabs(condensed_plans[k][v] - stagewise_plans[k][v]));
    rows.push_back(stagewise);
  }
}

}  // namespace

std::vector<HorizonSweepRow> run_horizon_sweep(int passes, double max_time, int only_horizon) {
  std::vector<HorizonSweepRow> rows;
  const auto wanted = [only_horizon](int horizon) { return only_horizon == 0 || only_horizon == horizon; };
  if (wanted(25)) sweep_horizon<dyn_coupled_hp25::Traits, dyn_coupled_hp25_ipm::Traits>(passes, max_time, rows);
  if (wanted(50)) sweep_horizon<dyn_coupled_hp50::Traits, dyn_coupled_hp50_ipm::Traits>(passes, max_time, rows);
  if (wanted(100)) sweep_horizon<dyn_coupled_hp100::Traits, dyn_coupled_hp100_ipm::Traits>(passes, max_time, rows);
  if (wanted(200)) sweep_horizon<dyn_coupled_hp200::Traits, dyn_coupled_hp200_ipm::Traits>(passes, max_time, rows);
  if (rows.empty()) throw std::runtime_error("the horizon sweep has Hp = 25, 50, 100 and 200, not " + std::to_string(only_horizon));
  return rows;
}
#else
std::vector<HorizonSweepRow> run_horizon_sweep(int, double, int) {
  throw std::runtime_error("this build has no horizon-sweep solvers (runtime/bench/CMakeLists.txt writes them when dyn_coupled_hp25 is built)");
}
#endif

std::string horizon_sweep_markdown(const std::vector<HorizonSweepRow>& rows, const std::string& command) {
  std::ostringstream out;
  out << "# " << command << "\n\n"
      << "| Hp | method | variant | steps | not optimal | step median µs | p99 µs | p99/median | iterations median / max | "
         "warm-start solves | warm active sets median / max | sizeof(Workspace) KiB | max |Δu| vs condensed |\n"
      << "| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  char line[512], warm[64], rounds[64];
  for (const auto& r : rows) {
    std::snprintf(warm, sizeof warm, "—");
    std::snprintf(rounds, sizeof rounds, "—");
    if (r.warm_solves >= 0) {
      std::snprintf(warm, sizeof warm, "%d", r.warm_solves);
      std::snprintf(rounds, sizeof rounds, "%.0f / %.0f", r.warm_rounds.median, r.warm_rounds.max);
    }
    std::snprintf(line, sizeof line, "| %d | %s | %s | %d | %d | %.1f | %.1f | %.2f | %.0f / %.0f | %s | %s | %.1f | %.1e |\n",
                  r.horizon, r.method.c_str(), r.variant.c_str(), r.steps, r.not_optimal, r.step_us.median, r.step_us.p99,
                  r.step_us.p99 / r.step_us.median, r.iterations.median, r.iterations.max, warm, rounds,
                  static_cast<double>(r.workspace_bytes) / 1024.0, r.max_input_difference);
    out << line;
  }
  // Each method's growth from Hp = 25 to 100 (the measure of linear scaling: x4 for a
  // linear method) and from 100 to 200.
  const auto at = [&rows](const std::string& method, int horizon) -> const HorizonSweepRow* {
    for (const auto& r : rows)
      if (r.method == method && r.horizon == horizon) return &r;
    return nullptr;
  };
  std::vector<std::string> methods;  // in the order the rows have them
  for (const auto& r : rows)
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
  for (const std::string& method : methods) {
    for (const auto& [from, to] : {std::pair<int, int>{25, 100}, std::pair<int, int>{100, 200}}) {
      const HorizonSweepRow *a = at(method, from), *b = at(method, to);
      if (!a || !b) continue;
      std::snprintf(line, sizeof line, "\n%s, Hp = %d -> %d: step median x%.2f, workspace x%.2f", method.c_str(), from, to,
                    b->step_us.median / a->step_us.median,
                    static_cast<double>(b->workspace_bytes) / static_cast<double>(a->workspace_bytes));
      out << line;
    }
  }
  out << "\n";
  return out.str();
}

}  // namespace mpcbench
