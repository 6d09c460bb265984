#include "mpcbench/horizon_sweep.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "mpcbench/bench_driver.h"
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

template <class Condensed, class Stagewise>
void sweep_horizon(int passes, double max_time, std::vector<MethodRow>& rows) {
  static_assert(Condensed::kHorizon == Stagewise::kHorizon, "one horizon per pair");
  const auto inputs = record_closed_loop<Condensed>(Condensed::kName, dyn_coupled_corner_run(), mpcgen::sim::make_thesis_corner(),
                                                    {}, max_time);
  Replayed condensed, stagewise;
  rows.push_back(replay<Condensed>(inputs, passes, condensed));
  // The stage-wise method as described (its warm start), without a warm start, and shifted.
  for (const Start start : {Start::kDescription, Start::kNoWarmStart, Start::kShifted}) {
    rows.push_back(replay<Stagewise>(inputs, passes, stagewise, start));
    compare_with(condensed, stagewise, rows.back());
  }
}

}  // namespace

std::vector<MethodRow> run_horizon_sweep(int passes, double max_time, int only_horizon) {
  std::vector<MethodRow> rows;
  const auto wanted = [only_horizon](int horizon) { return only_horizon == 0 || only_horizon == horizon; };
  if (wanted(25)) sweep_horizon<dyn_coupled_hp25::Traits, dyn_coupled_hp25_ipm::Traits>(passes, max_time, rows);
  if (wanted(50)) sweep_horizon<dyn_coupled_hp50::Traits, dyn_coupled_hp50_ipm::Traits>(passes, max_time, rows);
  if (wanted(100)) sweep_horizon<dyn_coupled_hp100::Traits, dyn_coupled_hp100_ipm::Traits>(passes, max_time, rows);
  if (wanted(200)) sweep_horizon<dyn_coupled_hp200::Traits, dyn_coupled_hp200_ipm::Traits>(passes, max_time, rows);
  if (rows.empty()) throw std::runtime_error("the horizon sweep has Hp = 25, 50, 100 and 200, not " + std::to_string(only_horizon));
  return rows;
}
#else
std::vector<MethodRow> run_horizon_sweep(int, double, int) {
  throw std::runtime_error("this build has no horizon-sweep solvers (runtime/bench/CMakeLists.txt writes them when dyn_coupled_hp25 is built)");
}
#endif

std::string horizon_sweep_markdown(const std::vector<MethodRow>& rows, const std::string& command) {
  std::ostringstream out;
  out << method_rows_markdown(rows, command);
  char line[512];
  // Each method's growth from Hp = 25 to 100 (the measure of linear scaling: x4 for a
  // linear method) and from 100 to 200.
  const auto at = [&rows](const std::string& method, int horizon) -> const MethodRow* {
    for (const auto& r : rows)
      if (r.method == method && r.horizon == horizon) return &r;
    return nullptr;
  };
  std::vector<std::string> methods;  // in the order the rows have them
  for (const auto& r : rows)
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
  for (const std::string& method : methods) {
    for (const auto& [from, to] : {std::pair<int, int>{25, 100}, std::pair<int, int>{100, 200}}) {
      const MethodRow *a = at(method, from), *b = at(method, to);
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
