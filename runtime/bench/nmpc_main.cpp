// mpcnmpc: the NMPC reference (issue 4, item 2; docs/benchmarks.md "NMPC reference"). Runs the
// thesis-corner closed loops of kin_lat_hp25 (tables 7.1.2 Hp = 25 and 7.1.3), dyn_lat_hp25
// (table 7.1.5) and the coupled kin_coupled_hp25 / dyn_coupled_hp25 (tables 7.2.2, 7.2.4) twice
// on the same scenario: with the generated LTV solver and with the full
// nonlinear MPC solved by Ipopt (nmpc_solver.h), and prints dz, zmax, udev and the controller
// step time (median / max) of both as a Markdown table.
//
//   mpcnmpc [--max-time S] [--runs 7.1.2,7.1.3,7.1.5,7.2.2,7.2.4] [--tol 1e-8] [--gauss-newton] [--no-warm-start]
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dyn_coupled_hp25.h"
#include "dyn_lat_hp25.h"
#include "kin_coupled_hp25.h"
#include "kin_lat_hp25.h"
#include "mpcbench/nmpc_controller.h"
#include "mpcgen/sim/cli/flag_checks.h"
#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/vehicle/plant.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/thesis/thesis_runs.h"

namespace {

using namespace mpcgen::sim;

struct Row {
  std::string table, label, controller, outcome;
  Indicators ind;
  double wall_s = 0.0;
  int failures = 0;
};

Row run_one(const ThesisRun& run, Controller& controller, const Path& path, const VehicleParams& params,
            double max_time) {
  auto plant = make_plant(run.plant, params);
  Scenario scenario = scenario_for(run, params);
  if (max_time > 0) scenario.max_time = max_time;
  scenario.record_log = false;
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult r = run_closed_loop(path, *plant, controller, scenario, params);
  Row row;
  row.table = run.table;
  row.label = run.label;
  row.controller = controller.name();
  row.ind = r.indicators;
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.outcome = r.indicators.left_road ? "left road"
                : !r.indicators.completed ? "not completed"
                : !r.indicators.reentered ? "no re-entry"
                                          : "completed";
  return row;
}

template <class Traits>
void run_pair(const ThesisRun& run, const Path& path, const VehicleParams& params, double max_time,
              const mpcbench::NmpcSettings& settings, std::vector<Row>& rows) {
  auto ltv = std::make_unique<GeneratedMpc<Traits>>(Traits::kName);
  rows.push_back(run_one(run, *ltv, path, params, max_time));
  std::cerr << "mpcnmpc: " << run.table << " LTV done (" << rows.back().wall_s << " s)\n";
  auto nmpc = std::make_unique<mpcbench::NmpcController<Traits>>(Traits::kName, settings);
  rows.push_back(run_one(run, *nmpc, path, params, max_time));
  rows.back().failures = nmpc->failures();
  std::cerr << "mpcnmpc: " << run.table << " NMPC done (" << rows.back().wall_s << " s)\n";
}

// The thesis runs mpcnmpc knows: the table, the run's label in thesis_runs, and its solver. One
// list serves --runs' default, its check and the dispatch.
using RunPair = void (*)(const ThesisRun&, const Path&, const VehicleParams&, double, const mpcbench::NmpcSettings&,
                         std::vector<Row>&);
struct NmpcRun {
  const char* table;
  const char* label;
  RunPair run;
};
const NmpcRun kRuns[] = {
    {"7.1.2", "Hp = 25", &run_pair<kin_lat_hp25::Traits>},
    {"7.1.3", "kinematic decoupled on dynamic plant", &run_pair<kin_lat_hp25::Traits>},
    {"7.1.5", "dynamic decoupled", &run_pair<dyn_lat_hp25::Traits>},
    {"7.2.2", "kinematic coupled", &run_pair<kin_coupled_hp25::Traits>},
    {"7.2.4", "dynamic coupled", &run_pair<dyn_coupled_hp25::Traits>},
};

std::string fmt(double v, int digits) {
  const char* formats[] = {"%.0f", "%.1f", "%.2f", "%.3f"};
  return number_text(formats[digits < 0 ? 0 : (digits > 3 ? 3 : digits)], v);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mpcnmpc: LTV solver vs. the nonlinear MPC (Ipopt) on the thesis corner"};
  double max_time = 0.0;
  std::vector<std::string> runs;  // (default: every run of kRuns)
  for (const NmpcRun& r : kRuns) runs.push_back(r.table);
  mpcbench::NmpcSettings settings;
  bool no_warm = false;
  using mpcgen::sim::cli::finite_within;
  // Every value is checked before the first run: the runs take minutes, and Ipopt keeps its
  // default for a value outside its range (a run with another setting than the one printed).
  app.add_option("--max-time", max_time, "shorten every run to this simulated time [s] (0: the scenario's)")
      ->check(finite_within(0.0, 1e5));
  app.add_option("--runs", runs, "comma-separated tables: 7.1.2 (kin_lat_hp25, Hp = 25), 7.1.3, 7.1.5, 7.2.2, 7.2.4")
      ->delimiter(',')
      ->check(CLI::IsMember(runs));  // (runs holds every table here, before the parse)
  app.add_option("--tol", settings.tol, "Ipopt tol")->check(finite_within(0.0, 1.0, true));
  app.add_option("--max-iter", settings.max_iter, "Ipopt max_iter per step")->check(CLI::Range(0, 100000));
  app.add_option("--print-level", settings.print_level, "Ipopt print_level (0: silent)")->check(CLI::Range(0, 12));
  app.add_flag("--gauss-newton", settings.gauss_newton,
               "exact cost Hessian without the constraints' curvature instead of Ipopt's L-BFGS");
  app.add_flag("--no-warm-start", no_warm, "start every NMPC solve from the reference rollout");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // --help is 0; every usage error is 1
  }
  settings.warm_start = !no_warm;

  const Path path = make_thesis_corner();
  const VehicleParams params;
  std::vector<Row> rows;
  for (const std::string& table : runs) {
    try {
      for (const NmpcRun& r : kRuns)
        if (table == r.table) r.run(*find_thesis_run(r.table, r.label), path, params, max_time, settings, rows);
    } catch (const std::exception& e) {
      std::cerr << "mpcnmpc: " << table << ": " << e.what() << "\n";
      return 1;
    }
  }

  std::cout << "| table | controller | outcome | sim. time [s] | dz [cm] | zmax [cm] | udev [deg] "
               "| step median [µs] | step max [µs] | iterations mean / max | Ipopt failures |\n"
               "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    const auto& i = r.ind;
    std::cout << "| " << r.table << " | " << r.controller << " | " << r.outcome << " | " << fmt(i.time, 2) << " | "
              << fmt(i.dz_cm, 2) << " | " << fmt(i.zmax_cm, 2) << " | " << fmt(i.udev_deg, 3) << " | "
              << fmt(i.tsol.median_us, 1) << " | " << fmt(i.tsol.max_us, 1) << " | " << fmt(i.iterations_mean, 1)
              << " / " << i.iterations_max << " | " << r.failures << " |\n";
  }
  std::cout << "\nIpopt tol " << settings.tol << ", Hessian "
            << (settings.gauss_newton ? "Gauss-Newton (cost Hessian)" : "limited-memory (L-BFGS)") << ", max_iter " << settings.max_iter << ", warm start "
            << (settings.warm_start ? "shifted previous solution" : "off")
            << (max_time > 0 ? ", runs shortened to max_time = " + number_text("%g", max_time) + " s" : std::string()) << "\n";
  return 0;
}
