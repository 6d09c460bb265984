// mpcbench: the benchmark of issue 4 (docs/benchmarks.md) and the QP export/import of
// docs/qp-format.md.
//
//   mpcbench                          every thesis variant on its thesis-corner closed loop
//   mpcbench --json FILE              ... and the report as JSON
//   mpcbench --dump-qp DIR            ... and every QP as DIR/<variant>/qp_NNNNNN{.txt,.stages.txt,.sol.txt}
//   mpcbench --solve-qp FILE [--variant NAME]   one QP file through the generated solver of its size
//   mpcbench --stress N [--seed S]    N random QPs of every solver's size with known answers (docs/stress.md)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

#include <CLI/CLI.hpp>

#include "mpcbench/bench_driver.h"
#include "mpcbench/calibration.h"
#include "mpcbench/axis_methods.h"
#include "mpcbench/horizon_sweep.h"
#include "mpcgen/sim/sweep/sweep_job.h"
#include "mpcbench/stress_run.h"
#include "mpcgen/sim/cli/flag_checks.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/thesis/thesis_report.h"

namespace fs = std::filesystem;
using namespace mpcbench;

namespace {

// The thesis-corner run of a variant: its own row in tables 7.1.2 / 7.1.3 / 7.1.5 / 7.2.2 / 7.2.4
// (the first one; not the cruise run 6.5.1, the stability runs 7.3.1 or the profile runs 7.4.1).
// A variant outside the thesis (a robust or free-first-step counterpart, thesis_report.h) drives
// the run of the thesis variant it stands for, so the two are timed on the same scenario.
const mpcgen::sim::ThesisRun* corner_run(const std::string& variant) {
  auto corner = [](const mpcgen::sim::ThesisRun& run) {
    return run.table != "6.5.1" && run.table != "7.3.1" && run.table != "7.4.1";
  };
  for (const auto& run : mpcgen::sim::thesis_runs())
    if (run.variant == variant && corner(run)) return &run;
  // A copy of a thesis variant drives the run of the variant it copies: with run-time data
  // (examples/runtime_data/, _runtime), with its soft sets per row (examples/soft_rows/, _row_soft).
  for (const std::string suffix : {"_runtime", "_row_soft"})
    if (variant.size() > suffix.size() && variant.compare(variant.size() - suffix.size(), suffix.size(), suffix) == 0)
      return corner_run(variant.substr(0, variant.size() - suffix.size()));
  // kin_lat_robust stands for all three horizons of Table 7.1.2: it takes Hp = 25's run, the
  // horizon it keeps.
  const mpcgen::sim::ThesisRun* first = nullptr;
  for (const std::string& formulation : mpcgen::sim::alternative_formulations())
    for (const auto& run : mpcgen::sim::thesis_runs())
      if (corner(run) && mpcgen::sim::alternative_variant(run.variant, formulation) == variant) {
        if (run.variant.find("hp25") != std::string::npos) return &run;
        if (!first) first = &run;
      }
  // A thesis variant linearised at its shifted plan (examples/shifted_linearization/) drives the
  // run of the variant it is a copy of.
  const std::string shifted = "_shifted";
  if (!first && variant.size() > shifted.size() &&
      variant.compare(variant.size() - shifted.size(), shifted.size(), shifted) == 0)
    return corner_run(variant.substr(0, variant.size() - shifted.size()));
  return first;
}

int solve_file(const std::string& file, const std::string& variant_name, int repeats,
               const std::vector<std::unique_ptr<VariantBench>>& benches) {
  QpData qp;
  try {
    qp = read_qp_file(file);
  } catch (const QpFileError& e) {
    std::cerr << "mpcbench: " << e.what() << "\n";
    return 2;
  }
  std::vector<VariantBench*> fits;
  for (const auto& b : benches)
    if (b->num_variables() == qp.n && b->num_constraints() == qp.m) fits.push_back(b.get());
  VariantBench* chosen = nullptr;
  if (!variant_name.empty()) {
    for (const auto& b : benches)
      if (b->name() == variant_name) chosen = b.get();
    if (!chosen) {
      std::cerr << "mpcbench: unknown variant '" << variant_name << "'\n";
      return 2;
    }
    if (chosen->num_variables() != qp.n || chosen->num_constraints() != qp.m) {
      std::cerr << "mpcbench: " << file << ": n = " << qp.n << ", m = " << qp.m << " does not fit " << variant_name
                << " (n = " << chosen->num_variables() << ", m = " << chosen->num_constraints() << ")\n";
      return 2;
    }
  } else {
    // The folder name --dump-qp used, if it names a solver of this size; else the only fit.
    const std::string folder = fs::absolute(fs::path(file)).parent_path().filename().string();
    for (auto* b : fits)
      if (b->name() == folder) chosen = b;
    if (!chosen && fits.size() == 1) chosen = fits.front();
    if (!chosen) {
      std::cerr << "mpcbench: " << file << ": n = " << qp.n << ", m = " << qp.m;
      if (fits.empty()) {
        std::cerr << " fits no generated solver; sizes:";
        for (const auto& b : benches) std::cerr << " " << b->name() << " (" << b->num_variables() << ", " << b->num_constraints() << ")";
      } else {
        std::cerr << " fits several solvers, choose one with --variant:";
        for (auto* b : fits) std::cerr << " " << b->name();
      }
      std::cerr << "\n";
      return 2;
    }
  }
  SolveQpReport r;
  try {
    r = chosen->solve(qp, repeats);
  } catch (const std::invalid_argument& e) {  // rows denser than the solver's structural spans
    std::cerr << "mpcbench: " << file << ": " << e.what() << "\n";
    return 2;
  }
  std::printf("file %s\nvariant %s\nn %d\nm %d\nstatus %s\niterations %d\nactive %d\n", file.c_str(),
              r.variant.c_str(), qp.n, qp.m, r.status.c_str(), r.iterations, r.active);
  std::printf("objective %s\nprimal_residual %s\ndual_residual %s\nmax_violation %s\n", format_number(r.objective).c_str(),
              format_number(r.primal_residual).c_str(), format_number(r.dual_residual).c_str(),
              format_number(r.violation).c_str());
  std::printf("time_us min %.3f median %.3f max %.3f (solve_qp, cold, %d repetitions)\n", r.time_us.min,
              r.time_us.median, r.time_us.max, r.time_us.count);
  std::printf("x");
  for (double v : r.x) std::printf(" %s", format_number(v).c_str());
  std::printf("\n");
  return r.status_code == 0 ? 0 : 1;
}

std::string command_line(int argc, char** argv) {
  std::string s = "mpcbench";
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Benchmark of the generated solvers against Ipopt on their closed-loop QPs (docs/benchmarks.md)."};
  std::vector<std::string> variants;
  std::string dump_dir, solve_qp, json_file, markdown_file;
  int repeats = 5, ipopt_every = 0, ipopt_qps = 100, dump_every = 1, passes = 1;
  double max_time = 0;
  bool no_ipopt = false, stability = false, no_footprint = false, no_compile_time = false, list = false;
  app.add_option("--variant", variants, "only these variants (repeatable); with --solve-qp: the solver to use");
  auto* dump_option =
      app.add_option("--dump-qp", dump_dir, "write every QP to DIR/<variant>/qp_NNNNNN.txt (+ .stages.txt, .sol.txt)")
          ->check(mpcgen::sim::cli::non_empty("a folder name"));
  app.add_option("--dump-every", dump_every, "with --dump-qp: only every k-th QP")
      ->check(CLI::PositiveNumber)
      ->needs(dump_option);
  app.add_option("--solve-qp", solve_qp, "solve one QP file (docs/qp-format.md) with the generated solver of its size")
      ->check(mpcgen::sim::cli::non_empty("a file name"));
  app.add_option("--json", json_file, "also write the report as JSON")->check(mpcgen::sim::cli::non_empty("a file name"));
  app.add_option("--markdown", markdown_file, "also write the Markdown report to a file")
      ->check(mpcgen::sim::cli::non_empty("a file name"));
  app.add_option("--repeats", repeats, "timing repetitions per QP; the minimum is reported")->check(CLI::PositiveNumber);
  app.add_option("--passes", passes,
                 "time every run's QPs in this many passes over all runs, spread over the whole benchmark; "
                 "each QP keeps its minimum (a shared machine that changes speed for minutes at a time)")
      ->check(CLI::PositiveNumber);
  auto* no_ipopt_flag = app.add_flag("--no-ipopt", no_ipopt, "skip Ipopt (timings of the generated solver only)");
  app.add_option("--ipopt-every", ipopt_every, "Ipopt on every k-th QP (0: about --ipopt-qps QPs per run)")
      ->check(CLI::NonNegativeNumber)
      ->excludes(no_ipopt_flag);
  app.add_option("--ipopt-qps", ipopt_qps, "QPs per run for Ipopt when --ipopt-every is 0")
      ->check(CLI::PositiveNumber)
      ->excludes(no_ipopt_flag);
  app.add_option("--max-time", max_time, "shorten every closed loop to this many simulated seconds (0: the whole loop)")
      ->check(mpcgen::sim::cli::finite_within(0.0, 1e5));
  app.add_flag("--stability", stability, "also the stability runs of table 7.3.1 (constant 10..16 m/s)");
  app.add_flag("--no-footprint", no_footprint, "skip the footprint table");
  app.add_flag("--no-compile-time", no_compile_time, "footprint without timing the compiler");
  app.add_flag("--list", list, "list the solvers this build has and exit");
  std::string shift_warm_start;
  app.add_option("--shift-warm-start", shift_warm_start,
                 "on or off: override each solver's Settings::shift_warm_start (default: its description's solver.warm_start)")
      ->check(CLI::IsMember({"on", "off"}));
  long long stress = 0;
  std::uint64_t seed = 1;
  std::string stress_failures;
  auto* stress_option = app.add_option("--stress", stress, "solve N random QPs with known answers of every solver's size "
                                       "(docs/stress.md); exit 1 on a wrong answer")
                            ->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "with --stress: the seed of the instances")->needs(stress_option);
  app.add_option("--stress-failures", stress_failures, "with --stress: write every wrongly answered QP to DIR")
      ->check(mpcgen::sim::cli::non_empty("a folder name"))
      ->needs(stress_option);
  bool horizon_sweep = false;
  int sweep_passes = 3;
  auto* sweep_option = app.add_flag("--horizon-sweep", horizon_sweep,
                                    "dyn_coupled at Hp = 25, 50, 100, 200 with both QP methods (docs/benchmarks.md)");
  bool axis_methods = false;
  app.add_flag("--axis-methods", axis_methods,
               "the axis tracker's point-to-point moves with both QP methods, warm and cold (docs/benchmarks.md)")
      ->excludes(sweep_option);
  app.add_option("--sweep-passes", sweep_passes,
                 "with --horizon-sweep or --axis-methods: replays of each run (each step keeps its fastest)")
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // (--help is 0; every usage error is 2: 1 is a failed run or a wrong answer)
  }
  if (app.count("--sweep-passes") > 0 && !horizon_sweep && !axis_methods) {
    std::cerr << "mpcbench: --sweep-passes needs --horizon-sweep or --axis-methods\n";
    return 2;
  }
  // Each mode reads only its own flags (the closed-loop benchmark, the default, reads the rest).
  using mpcgen::sim::cli::flag_not_read;
  const std::string unread =
      horizon_sweep || axis_methods
          ? flag_not_read(app, horizon_sweep ? "--horizon-sweep" : "--axis-methods",
                          {"--horizon-sweep", "--axis-methods", "--sweep-passes", "--max-time", "--markdown"})
      : list              ? flag_not_read(app, "--list", {"--list"})
      : stress > 0        ? flag_not_read(app, "--stress", {"--stress", "--seed", "--stress-failures", "--variant"})
      : !solve_qp.empty() ? flag_not_read(app, "--solve-qp", {"--solve-qp", "--variant", "--repeats"})
                          : std::string();
  if (!unread.empty()) {
    std::cerr << "mpcbench: " << unread << "\n";
    return 2;
  }
  if (horizon_sweep || axis_methods) {
    try {
      const auto rows = horizon_sweep ? run_horizon_sweep(sweep_passes, max_time) : run_axis_methods(sweep_passes, max_time);
      const std::string report = horizon_sweep ? horizon_sweep_markdown(rows, command_line(argc, argv))
                                               : method_rows_markdown(rows, command_line(argc, argv));
      std::cout << report;
      if (!markdown_file.empty()) mpcgen::sim::sweep::write_file_atomically(markdown_file, report);
      int not_optimal = 0;
      for (const auto& r : rows) not_optimal += r.not_optimal;
      return not_optimal == 0 ? 0 : 1;
    } catch (const std::exception& e) {
      std::cerr << "mpcbench: " << e.what() << "\n";
      return 1;
    }
  }

  auto benches = make_variant_benches();
  if (list) {
    for (const auto& b : benches) {
      const auto* run = corner_run(b->name());
      std::printf("%-20s n = %3d  m = %3d  %s\n", b->name().c_str(), b->num_variables(), b->num_constraints(),
                  b->point_to_point()      ? "point-to-point moves"
                  : b->closed_loop() && run ? ("table " + run->table + " " + run->label).c_str()
                                            : "(no closed loop)");
    }
    return 0;
  }
  if (stress > 0) {
    std::vector<VariantBench*> chosen;
    for (const auto& v : variants) {
      bool known = false;
      for (const auto& b : benches) known = known || b->name() == v;
      if (!known) {
        std::cerr << "mpcbench: --variant: unknown solver '" << v << "' (see --list)\n";
        return 2;
      }
    }
    for (const auto& b : benches)
      if (variants.empty() || std::find(variants.begin(), variants.end(), b->name()) != variants.end())
        chosen.push_back(b.get());
    StressOptions so;
    so.count = stress;
    so.seed = seed;
    so.failures_dir = stress_failures;
    try {
      const StressReport rep = run_stress(chosen, so);
      std::cout << "# " << command_line(argc, argv) << "\n\n" << stress_markdown(rep);
      return rep.wrong() == 0 ? 0 : 1;
    } catch (const std::exception& e) {
      std::cerr << "mpcbench: " << e.what() << "\n";
      return 1;
    }
  }
  if (!solve_qp.empty()) {
    if (variants.size() > 1) {
      std::cerr << "mpcbench: --solve-qp takes at most one --variant\n";
      return 2;
    }
    return solve_file(solve_qp, variants.empty() ? "" : variants.front(), repeats, benches);
  }

  try {
    const std::set<std::string> wanted(variants.begin(), variants.end());
    for (const auto& w : wanted) {
      bool known = false;
      for (const auto& b : benches) known = known || (b->name() == w && (b->closed_loop() || b->point_to_point()));
      if (!known) {
        std::cerr << "mpcbench: '" << w << "' is not a closed-loop variant of this build (see --list)\n";
        return 2;
      }
    }
    const mpcgen::sim::Path path = mpcgen::sim::make_thesis_corner();
    const mpcgen::sim::VehicleParams params;
    RunOptions options;
    options.max_time = max_time;
    options.analyse.repeats = repeats;
    options.analyse.ipopt_every = no_ipopt ? -1 : ipopt_every;
    options.analyse.ipopt_target = ipopt_qps;
    options.analyse.dump_every = dump_every;
    options.analyse.shift_warm_start = shift_warm_start.empty() ? -1 : shift_warm_start == "on" ? 1 : 0;

    std::vector<VariantReport> reports;
    std::vector<VariantReport> stability_reports;
    // The machine unit is timed with --passes after every run and every run's retiming, and keeps
    // its minimum: as many chances at the machine's fastest state as the runs get.
    double calibration_us = std::numeric_limits<double>::infinity();
    const auto time_unit = [&calibration_us, passes] {
      if (passes > 1) calibration_us = std::min(calibration_us, eigen_cholesky_solve_median_us());
    };
    for (const auto& b : benches) {
      if (!wanted.empty() && !wanted.count(b->name())) continue;
      // A vehicle variant drives its thesis-corner run; an axis tracker its point-to-point moves.
      const auto* run = b->closed_loop() ? corner_run(b->name()) : nullptr;
      if (!run && !b->point_to_point()) continue;
      if (!dump_dir.empty()) {
        options.analyse.dump_dir = dump_dir + "/" + b->name();
        fs::create_directories(options.analyse.dump_dir);
      }
      std::cerr << "mpcbench: " << b->name() << " on "
                << (run ? "table " + run->table + " " + run->label : std::string("point-to-point moves")) << " ..."
                << std::flush;
      const auto t0 = Clock::now();
      VariantReport rep = run ? b->run(*run, path, params, options, nullptr) : b->run_point_to_point(options);
      if (!no_footprint) {
        rep.footprint = measure_footprint(*b, !no_compile_time);
        rep.has_footprint = true;
      }
      std::cerr << " " << rep.steps << " QPs, " << std::chrono::duration<double>(Clock::now() - t0).count() << " s\n";
      reports.push_back(std::move(rep));
      time_unit();
    }
    if (stability) {
      RunOptions sopt = options;
      sopt.analyse.dump_dir.clear();
      sopt.analyse.ipopt_every = -1;  // timings only
      for (const auto& run : mpcgen::sim::thesis_runs()) {
        if (run.table != "7.3.1") continue;
        for (const auto& b : benches)
          if (b->name() == run.variant && (wanted.empty() || wanted.count(b->name()))) {
            std::cerr << "mpcbench: " << b->name() << " on table 7.3.1 " << run.label << " ...\n";
            stability_reports.push_back(b->run(run, path, params, sopt, nullptr));
            time_unit();
          }
      }
    }

    // Further passes: every run's QPs timed again, run after run, so that each QP's minimum comes
    // from whichever pass found the machine at its fastest.
    for (int pass = 2; pass <= passes; ++pass) {
      std::cerr << "mpcbench: pass " << pass << " of " << passes << " ..." << std::flush;
      const auto t0 = Clock::now();
      for (auto* group : {&reports, &stability_reports})
        for (auto& rep : *group) {
          if (rep.retimer) rep.retimer->retime(rep);
          time_unit();
        }
      std::cerr << " " << std::chrono::duration<double>(Clock::now() - t0).count() << " s\n";
    }
    if (passes == 1) calibration_us = eigen_cholesky_solve_median_us();

    ReportOptions ro;
    ro.command = command_line(argc, argv);
    std::ostringstream notes;
    if (passes > 1)
      notes << "- " << passes << " passes over all runs, one after another, each timing every QP " << repeats
            << " times: each QP's minimum of the " << passes * repeats
            << " kept, and the machine unit's minimum over its timings after every run's pass; Ipopt: ";
    else
      notes << "- each QP timed " << repeats << " times (minimum kept); Ipopt: ";
    notes << (no_ipopt ? std::string("skipped") : "solve_with_ipopt (Ipopt, exact Hessian, MUMPS, tol 1e-12, + "
                                                    "active-set KKT polish) on every k-th QP of the run, timed once")
          << "\n";
    if (max_time > 0) notes << "- closed loops shortened to " << max_time << " s\n";
    notes << "- step = check_input + linearize + condense + solve_qp + recover; warm = in the recorded order, "
             "workspace carried over (as in the closed loop); cold = reset before every QP\n";
    ro.notes = notes.str();
    ro.calibration_us = calibration_us;
    const MachineInfo mi = machine_info();
    std::string md = markdown_report(mi, reports, ro);
    if (!stability_reports.empty()) {
      ReportOptions so;
      md += "\n### Stability runs (table 7.3.1), timings only\n\n";
      std::string s = markdown_report(mi, stability_reports, so);
      const auto a = s.find("| variant");
      const auto e = s.find("\n### Against");
      md += s.substr(a, e - a);
    }
    std::cout << md;
    // (written whole to a temporary file, then renamed: a failed write leaves nothing behind)
    if (!markdown_file.empty()) mpcgen::sim::sweep::write_file_atomically(markdown_file, md);
    if (!json_file.empty()) {
      std::vector<VariantReport> all = reports;
      all.insert(all.end(), stability_reports.begin(), stability_reports.end());
      mpcgen::sim::sweep::write_file_atomically(json_file, json_report(mi, all, ro));
    }
  } catch (const std::exception& e) {
    std::cerr << "mpcbench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
