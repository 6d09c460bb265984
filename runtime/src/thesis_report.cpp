#include "mpcgen/sim/thesis_report.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "mpcgen/sim/run_log_csv.h"

namespace mpcgen::sim {

std::vector<ThesisComparison> run_thesis_reproduction(const VariantRegistry& variants, const Path& path,
                                                      const VehicleParams& params, std::ostream* progress,
                                                      bool record_logs, KinematicHeading heading) {
  std::vector<ThesisComparison> out;
  for (const ThesisRun& run : thesis_runs()) {
    ThesisComparison c;
    c.run = &run;
    c.built = variants.contains(run.variant);
    if (c.built) {
      auto controller = variants.create(run.variant);
      auto plant = make_plant(run.plant, params);
      Scenario scenario = scenario_for(run, params);
      scenario.record_log = record_logs;
      scenario.kinematic_heading = heading;
      c.result = run_closed_loop(path, *plant, *controller, scenario, params);
      if (progress) *progress << "Table " << run.table << "  " << indicator_table_row(c.result) << "\n";
    } else if (progress) {
      *progress << "Table " << run.table << "  " << run.variant << ": not built, skipped\n";
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::string thesis_run_slug(const ThesisRun& run) {
  std::string slug = "table_" + run.table + "_" + run.label;
  for (char& ch : slug) ch = std::isalnum(static_cast<unsigned char>(ch)) ? static_cast<char>(std::tolower(ch)) : '_';
  std::string out;
  for (char ch : slug)
    if (ch != '_' || (!out.empty() && out.back() != '_')) out += ch;
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

namespace {

std::string cell(double ours, double thesis, bool thesis_fails, int decimals = 1) {
  char buf[64];
  if (thesis_fails)
    std::snprintf(buf, sizeof buf, "%.*f (Fails)", decimals, ours);
  else
    std::snprintf(buf, sizeof buf, "%.*f (%.*f)", decimals, ours, decimals, thesis);
  return buf;
}

std::string result_text(const Indicators& k) {
  if (!k.failure()) return "ok";
  std::string s = "**Fails**:";
  if (k.left_road) s += " left the road";
  if (!k.completed) s += " unfinished";
  if (!k.reentered) s += " no re-entry";
  return s;
}

}  // namespace

std::string thesis_comparison_markdown(const std::vector<ThesisComparison>& comparisons,
                                       const VehicleParams& p, const CornerGeometry& g,
                                       KinematicHeading heading) {
  std::string md;
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "Assumptions: vehicle m = %.0f kg, Iz = %.0f kg m^2, lf = %.3f m, lr = %.3f m, Cf = Cr = %.3g N/rad "
                "(Cadillac SRX, Althoff and Dolan 2014); mu = %.2f, g = %.2f. Test corner: %.0f m straight, "
                "left arc R = %.1f m over %.0f deg with %.1f m clothoids at each end, %.0f m straight, road %.0f m "
                "wide, waypoints every %.3f m. \"Dynamic plant\" = bicycle with linear tyres, RK4 on 1 ms sub-steps. "
                "Kinematic variants measure %s.\n\n"
                "Cells read ours (thesis). Tsol: ours is the mean whole controller step in microseconds, "
                "the thesis's is milliseconds of MATLAB + CVXGEN.\n",
                p.mass, p.yaw_inertia, p.lf, p.lr, p.cf, p.mu, p.gravity, g.straight_in, g.radius, g.angle_deg,
                g.transition_length, g.straight_out, g.width, g.spacing,
                heading == KinematicHeading::kYaw ? "the yaw angle and vx" : "the course angle and the speed");
  md += buf;
  std::string table;
  for (const ThesisComparison& c : comparisons) {
    if (c.run->table != table) {
      table = c.run->table;
      md += "\n### Table " + table + "\n\n";
      md += "| run | variant | dz [cm] | zmax [cm] | Tsol ours [us] (thesis [ms]) | p99 [us] | udev [deg] | result |\n";
      md += "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    }
    const ThesisFigures& t = c.run->thesis;
    md += "| " + c.run->label + " | `" + c.run->variant + "` | ";
    if (!c.built) {
      md += "not built | | | | | |\n";
      continue;
    }
    const Indicators& k = c.result.indicators;
    std::snprintf(buf, sizeof buf, "%.1f", k.tsol.p99_us);
    md += cell(k.dz_cm, t.dz_cm, t.fails) + " | " + cell(k.zmax_cm, t.zmax_cm, t.fails) + " | " +
          cell(k.tsol.mean_us, t.tsol_ms, t.fails) + " | " + buf + " | " +
          cell(k.udev_deg, t.udev_deg, t.fails, 2) + " | " + result_text(k) + (t.fails ? " (thesis: Fails)" : "") +
          " |\n";
  }
  return md;
}

}  // namespace mpcgen::sim
