// Results of the bench tool and their Markdown / JSON forms.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace mpcbench {

struct Stats {
  int count = 0;
  double median = 0, p99 = 0, max = 0, mean = 0, min = 0;
};
Stats compute_stats(std::vector<double> values);  // p99: nearest-rank

struct Footprint {
  std::size_t workspace_bytes = 0;  // sizeof(Workspace)
  long text_bytes = -1;             // .text* of the compiled solver (libmpcgen_solver_<name>.a), -1 unknown
  long stack_solve_bytes = -1;      // -fstack-usage of solve() alone (static frame), -1 unknown
  long stack_max_bytes = -1;        // largest frame of any function in the solver
  long stack_total_bytes = -1;      // sum of all frames: an upper bound of solve()'s stack (no recursion)
  std::string stack_qualifier;      // "static", "dynamic", ... as reported by GCC
  double compile_seconds = -1;      // wall time of the compiler on <name>.cpp, -1 not measured
};

struct VariantReport;
// Times a report's recorded QPs once more (mpcbench --passes): each phase keeps its per-QP minimum
// over every pass, and the report's statistics are recomputed from those.
class Retimer {
 public:
  virtual ~Retimer() = default;
  virtual void retime(VariantReport& report) = 0;
};

struct VariantReport {
  std::string variant, table, label, plant, strategy;
  int n = 0, m = 0;
  int steps = 0;           // QPs recorded (controller calls)
  bool completed = false;  // the closed loop drove the road without failure (indicators)
  int repeats = 0;         // timing repetitions per QP (minimum kept)
  int passes = 1;          // timed passes (mpcbench --passes), each `repeats` times per QP, minimum over all
  bool shift_warm_start = false;  // the warm replay moved the active set one stage on per QP

  // Per-QP minimum over the repetitions, in microseconds.
  Stats check, linearize, condense, qp_warm, qp_cold, recover, step_warm, step_cold;
  Stats iterations_warm, iterations_cold;
  int nonoptimal_warm = 0, nonoptimal_cold = 0;
  double max_cold_warm_dx = 0;  // max |x_cold - x_warm| over all QPs

  // Ipopt on every ipopt_every-th QP.
  int ipopt_every = 0, ipopt_count = 0, ipopt_failures = 0;
  Stats ipopt;                       // µs per QP (solve_with_ipopt: Ipopt + KKT polish)
  Stats qp_warm_subset, qp_cold_subset, step_warm_subset;  // the same QPs as ipopt
  double ratio_qp_warm = 0, ratio_qp_cold = 0, ratio_step_warm = 0;  // median(Ipopt) / median(ours)
  double min_ratio_qp_warm = 0;      // smallest per-QP ratio Ipopt / ours (warm QP)
  double max_du = 0;                 // max |u - u_ipopt| over all inputs of the horizon
  double max_rel_objective = 0;      // max |J - J_ipopt| / max(1, |J_ipopt|)
  double max_violation = 0;          // of our solutions (all QPs)
  double max_violation_ipopt = 0;

  bool has_footprint = false;
  Footprint footprint;
  std::shared_ptr<Retimer> retimer;  // (null: the report cannot be timed again)
};

struct MachineInfo {
  std::string cpu, compiler, cxx_flags_release, build_type, date;
  int nproc = 0;
};
MachineInfo machine_info();  // /proc/cpuinfo, nproc, __VERSION__, the build's CMAKE_CXX_FLAGS_RELEASE

struct ReportOptions {
  std::string command;  // the command line, quoted in the header
  std::string notes;    // extra lines (subsampling etc.)
  double calibration_us = 0;  // eigen_cholesky_solve_median_us() of this run; 0: not reported
};

std::string markdown_report(const MachineInfo& machine, const std::vector<VariantReport>& reports,
                            const ReportOptions& options);
std::string json_report(const MachineInfo& machine, const std::vector<VariantReport>& reports,
                        const ReportOptions& options);

}  // namespace mpcbench
