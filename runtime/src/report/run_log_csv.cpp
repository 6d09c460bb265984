#include "mpcgen/sim/report/run_log_csv.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace mpcgen::sim {

void write_run_log_csv(std::ostream& out, const RunResult& run) {
  out << "t,s,waypoint,X,Y,psi,vx,vy,r,delta,a,delta_ref,v_ref,a_ref,offset,step_us,iterations,status\n";
  char line[512];
  for (const StepRecord& r : run.log) {
    std::snprintf(line, sizeof line,
                  "%.2f,%.4f,%zu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.3f,%d,%d\n",
                  r.t, r.s, r.waypoint, r.X, r.Y, r.psi, r.vx, r.vy, r.r, r.delta, r.a, r.delta_ref,
                  r.v_ref, r.a_ref, r.offset, r.step_us, r.iterations, r.status);
    out << line;
  }
}

void write_run_log_csv(const std::string& file, const RunResult& run) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file + ": cannot open for writing");
  write_run_log_csv(out, run);
  if (!out) throw std::runtime_error(file + ": write failed");
}

std::string indicator_table_header() {
  char line[256];
  std::snprintf(line, sizeof line, "%-18s %-15s %-9s %-8s | %7s %7s %8s %8s %8s %8s %7s %6s %s",
                "controller", "plant", "strategy", "profile", "dz[cm]", "zmax[cm]", "Tmean", "Tmed",
                "Tp99", "Tmax[us]", "udev[d]", "iter", "result");
  return line;
}

std::string indicator_verdict(const Indicators& k) {
  std::string status = "ok";
  if (k.failure()) {
    status = "FAIL(";
    if (k.left_road) status += "left road ";
    if (!k.completed) status += "unfinished ";
    if (!k.reentered) status += "no re-entry ";
    if (k.no_steps()) status += "no control step ";
    status.back() = ')';
  }
  if (k.nonoptimal_steps > 0) status += " nonoptimal=" + std::to_string(k.nonoptimal_steps);
  if (k.deadline_steps > 0) status += " deadline=" + std::to_string(k.deadline_steps);
  return status;
}

std::string indicator_table_row(const RunResult& run) {
  const Indicators& k = run.indicators;
  const std::string status = indicator_verdict(k);
  char line[512];
  std::snprintf(line, sizeof line,
                "%-18s %-15s %-9s %-8s | %7.2f %7.2f %8.1f %8.1f %8.1f %8.1f %7.3f %6.2f %s",
                run.controller.c_str(), run.plant.c_str(), run.strategy.c_str(), run.profile.c_str(),
                k.dz_cm, k.zmax_cm, k.tsol.mean_us, k.tsol.median_us, k.tsol.p99_us, k.tsol.max_us,
                k.udev_deg, k.iterations_mean, status.c_str());
  return line;
}

}  // namespace mpcgen::sim
