#include "mpcgen/sim/thesis/thesis_sensitivity.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/sweep/indexed_jobs.h"
#include "mpcgen/sim/vehicle/vehicle_file.h"

namespace mpcgen::sim {

namespace {

const char* const kFreeFirstStep = "free first step";
const char* const kSecondCar = "bmw320i";

void drive_second_car(ReproductionSetup& s) {
  s.params = vehicle_preset(kSecondCar);
  s.car = kSecondCar;
}

std::string metres(double x) { return number_text("%g", x) + " m"; }

std::string indicators_cell(const ThesisComparison* c) {
  if (!c || !c->built) return "not built";
  const Indicators& k = c->result.indicators;
  if (k.failure()) return "fails";
  return deviation_text(k.dz_cm) + " / " + deviation_text(k.zmax_cm) + " / " + deviation_text(k.udev_deg);
}

std::string thesis_cell(const ThesisRun& run) {
  if (run.thesis.fails) return "fails";
  return thesis_figure_text(run.thesis.dz_cm) + " / " + thesis_figure_text(run.thesis.zmax_cm) + " / " +
         thesis_figure_text(run.thesis.udev_deg);
}

const char* outcome(const CriterionResult& k) { return !k.evaluated ? "n/a" : k.holds ? "yes" : "no"; }

std::string met_cell(const ConclusionResult& c) { return std::to_string(c.met) + " of " + std::to_string(c.evaluated); }

SensitivityCase run_case(const VariantRegistry& variants, const AssumptionSet& set, ReproductionParts parts) {
  SensitivityCase c{set, run_thesis_reproduction(variants, set.setup, nullptr, parts), {}};
  c.conclusions = evaluate_thesis_conclusions(c.rep);
  return c;
}

// Tables 6.5.1 and 7.1.2: the kinematic MPCs on the kinematic plant, what the closest set is scored on.
const std::vector<std::string>& kinematic_tables() {
  static const std::vector<std::string> tables{"6.5.1", "7.1.2"};
  return tables;
}
bool kinematic_table(const std::string& table) {
  return std::find(kinematic_tables().begin(), kinematic_tables().end(), table) != kinematic_tables().end();
}

}  // namespace

std::vector<AssumptionSet> one_at_a_time_sets(const ReproductionSetup& baseline) {
  std::vector<AssumptionSet> sets{{"", "", baseline}};
  auto changed = [&](const std::string& axis, const std::string& value, auto change) {
    AssumptionSet set{axis, value, baseline};
    change(set.setup);
    sets.push_back(set);
  };
  for (double r : {5.0, 10.0}) changed("corner radius", metres(r), [r](ReproductionSetup& s) { s.corner.radius = r; });
  for (double a : {190.0, 230.0})
    changed("corner angle", number_text("%g", a) + "°", [a](ReproductionSetup& s) { s.corner.angle_deg = a; });
  for (double e : {3.0, 10.0})
    changed("easing length", metres(e), [e](ReproductionSetup& s) { s.corner.transition_length = e; });
  changed("first-step rate row", "left out (free first step)",
          [](ReproductionSetup& s) { s.formulation = kFreeFirstStep; });
  changed("car", "BMW 320i (CommonRoad 2)", drive_second_car);
  for (double d : {0.02, 0.1})
    changed("waypoint spacing", metres(d), [d](ReproductionSetup& s) { s.corner.spacing = d; });
  return sets;
}

std::vector<AssumptionSet> closest_set_grid(const ReproductionSetup& baseline) {
  std::vector<AssumptionSet> grid;
  for (double radius : {5.0, 6.0, 7.0, 8.0, 10.0})
    for (double easing : {1.0, 2.0, 3.0, 4.0, 6.0, 9.0})
      for (double spacing : {0.02, 0.045, 0.1})
        for (int row_and_car = 0; row_and_car < 3; ++row_and_car) {
          // The thesis car with and without the first-step row, and the second car with it (its
          // controllers are built for the thesis formulation only).
          AssumptionSet set{"grid", "", baseline};
          set.setup.corner.radius = radius;
          set.setup.corner.transition_length = easing;
          set.setup.corner.spacing = spacing;
          if (row_and_car == 1) set.setup.formulation = kFreeFirstStep;
          if (row_and_car == 2) drive_second_car(set.setup);
          set.value = assumption_summary(set.setup);
          grid.push_back(set);
        }
  return grid;
}

std::string assumption_summary(const ReproductionSetup& s) {
  return "R " + metres(s.corner.radius) + ", " + number_text("%g", s.corner.angle_deg) + "°, easing " +
         metres(s.corner.transition_length) + ", " + (s.formulation == kFreeFirstStep ? "free u0" : "rate row on u0") +
         ", " + (s.car.empty() ? std::string("SRX") : s.car == kSecondCar ? std::string("BMW 320i") : s.car) + ", spacing " +
         metres(s.corner.spacing);
}

double kinematic_table_distance(const ThesisReproduction& rep) {
  double distance = 0.0;
  for (const ThesisComparison& c : rep.runs) {
    if (!kinematic_table(c.run->table)) continue;
    const Indicators& k = c.result.indicators;
    if (!c.built || k.failure()) {
      distance += kFailedRunDistance;
      continue;
    }
    const ThesisFigures& t = c.run->thesis;
    distance += std::fabs(k.dz_cm - t.dz_cm) + std::fabs(k.zmax_cm - t.zmax_cm) + 10.0 * std::fabs(k.udev_deg - t.udev_deg);
  }
  return distance;
}

ThesisSensitivity run_thesis_sensitivity(const VariantRegistry& variants, const ReproductionSetup& baseline,
                                         std::ostream* progress) {
  return run_thesis_sensitivity(variants, one_at_a_time_sets(baseline), closest_set_grid(baseline), progress);
}

ThesisSensitivity run_thesis_sensitivity(const VariantRegistry& variants, const std::vector<AssumptionSet>& sets,
                                         const std::vector<AssumptionSet>& grid, std::ostream* progress) {
  ThesisSensitivity out;
  const ReproductionParts tables_only{false, false, {}};
  const ReproductionParts kinematic_runs{false, false, kinematic_tables()};
  std::mutex progress_mutex;
  auto report = [&](const std::string& line) {
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    *progress << line << "\n";
  };
  out.cases.resize(sets.size());
  sweep::run_indexed_jobs(sets.size(), 0, [&](std::size_t k) {
    out.cases[k] = run_case(variants, sets[k], tables_only);
    const CompletionCount n = count_completed(out.cases[k].rep);
    report("sensitivity: " + (sets[k].axis.empty() ? std::string("the report's assumptions") : sets[k].axis + " " + sets[k].value) +
           ": " + std::to_string(n.ours) + " of " + std::to_string(n.built) + " completed");
  });
  out.grid.resize(grid.size());
  sweep::run_indexed_jobs(grid.size(), 0, [&](std::size_t k) {
    const ThesisReproduction rep = run_thesis_reproduction(variants, grid[k].setup, nullptr, kinematic_runs);
    GridPoint& p = out.grid[k];
    p.set = grid[k];
    p.distance = kinematic_table_distance(rep);
    for (const ThesisComparison& c : rep.runs) {
      if (!c.built || c.result.indicators.failure()) ++p.failed;
      if (c.run->table != "7.1.2") continue;
      if (c.run->label == "Hp = 10") p.zmax_hp10_cm = c.result.indicators.zmax_cm;
      if (c.run->label == "Hp = 25") p.zmax_hp25_cm = c.result.indicators.zmax_cm;
    }
  });
  for (std::size_t k = 1; k < out.grid.size(); ++k)
    if (out.grid[k].distance < out.grid[out.closest].distance) out.closest = k;
  if (!out.grid.empty()) {
    AssumptionSet closest = out.grid[out.closest].set;
    closest.axis = "closest set";
    out.closest_case = run_case(variants, closest, tables_only);
    report("sensitivity: closest set " + closest.value + ", distance " +
           number_text("%.1f", out.grid[out.closest].distance));
  }
  return out;
}

std::vector<CriterionDependence> criterion_dependences(const ThesisSensitivity& s) {
  std::vector<CriterionDependence> out;
  if (s.cases.empty()) return out;
  const SensitivityCase& base = s.cases.front();
  for (std::size_t i = 0; i < base.conclusions.size(); ++i) {
    for (std::size_t j = 0; j < base.conclusions[i].criteria.size(); ++j) {
      const CriterionResult& b = base.conclusions[i].criteria[j];
      CriterionDependence d{base.conclusions[i].id, b.text, b.text.find("Tsol") != std::string::npos, {}, {}};
      for (const SensitivityCase& c : s.cases) {
        const CriterionResult& k = c.conclusions.at(i).criteria.at(j);
        d.outcomes.push_back(outcome(k));
        const bool differs = !d.timing && k.evaluated && b.evaluated && k.holds != b.holds;
        if (differs && std::find(d.axes.begin(), d.axes.end(), c.set.axis) == d.axes.end()) d.axes.push_back(c.set.axis);
      }
      out.push_back(std::move(d));
    }
  }
  return out;
}

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// Per conclusion: the axes any of its criteria changes under.
std::vector<std::string> conclusion_axes(const std::vector<CriterionDependence>& deps, const std::string& id) {
  std::vector<std::string> axes;
  for (const CriterionDependence& d : deps)
    if (d.conclusion_id == id)
      for (const std::string& a : d.axes)
        if (std::find(axes.begin(), axes.end(), a) == axes.end()) axes.push_back(a);
  return axes;
}

// Whether any set gives the thesis's shape of Table 7.1.2, Hp = 10 deviating most.
std::string shape_sentence(const ThesisSensitivity& s) {
  int larger = 0;
  const GridPoint* best = nullptr;
  for (const GridPoint& p : s.grid) {
    if (p.failed || p.zmax_hp25_cm <= 0.0) continue;
    if (p.zmax_hp10_cm > p.zmax_hp25_cm) ++larger;
    if (!best || p.zmax_hp10_cm / p.zmax_hp25_cm > best->zmax_hp10_cm / best->zmax_hp25_cm) best = &p;
  }
  if (!best) return "";
  return "In " + std::to_string(larger) + " of the " + std::to_string(s.grid.size()) +
         " sets zmax(Hp = 10) exceeds zmax(Hp = 25) (the thesis: 9.4 times); the largest ratio is " +
         number_text("%.2f", best->zmax_hp10_cm / best->zmax_hp25_cm) + " (" + best->set.value + ": " +
         deviation_text(best->zmax_hp10_cm) + " against " + deviation_text(best->zmax_hp25_cm) + " cm).";
}

std::string case_name(const SensitivityCase& c) {
  return c.set.axis.empty() ? std::string("the report's") : c.set.axis + ": " + c.set.value;
}

}  // namespace

std::string thesis_sensitivity_markdown(const ThesisSensitivity& s) {
  if (s.cases.empty()) return "";
  const std::vector<CriterionDependence> deps = criterion_dependences(s);
  const SensitivityCase& base = s.cases.front();
  std::string md =
      "\n## Sensitivity to the assumptions\n\n"
      "The thesis states neither its corner's geometry, nor its car, nor whether its rate row binds the first "
      "step, nor its waypoint spacing ([Assumptions](#assumptions)). Here the table runs are driven again with one "
      "of those assumptions changed at a time, and every criterion of every conclusion is evaluated again (the "
      "retuned Table 7.3.1 is not rerun: its weights were tuned under the report's assumptions, so its two "
      "criteria read n/a). The second car is driven by the thesis's controllers generated for it (the "
      "`<variant>_bmw320i` solvers, written at build time from `examples/thesis/` with its constants, "
      "`runtime/CMakeLists.txt`), and its parameters give the references and the speed profile too. It is the "
      "BMW 320i of the CommonRoad vehicle models (vehicle 2: m = 1093 kg, Iz = 1792 kg m², lf = 1.156 m, lr = 1.422 m, "
      "cornering stiffness " +
      number_text("%.0f", vehicle_preset(kSecondCar).cf) + " / " + number_text("%.0f", vehicle_preset(kSecondCar).cr) +
      " N/rad front / rear, neutral steer (equal coefficients per newton of axle load) against the SRX's understeer).\n\n"
      "### One assumption at a time\n\n"
      "Completed of 30 (the thesis: 27), and the criteria met of those evaluated per conclusion.\n\n"
      "| assumption | value | completed |";
  for (const ConclusionResult& c : base.conclusions) md += " " + c.id + " |";
  md += "\n| --- | --- | --- |";
  for (std::size_t i = 0; i < base.conclusions.size(); ++i) md += " --- |";
  md += "\n";
  for (const SensitivityCase& c : s.cases) {
    const CompletionCount n = count_completed(c.rep);
    md += "| " + (c.set.axis.empty() ? std::string("the report's") : c.set.axis) + " | " +
          (c.set.axis.empty() ? assumption_summary(c.set.setup) : c.set.value) + " | " + std::to_string(n.ours) + " |";
    for (const ConclusionResult& k : c.conclusions) md += " " + met_cell(k) + " |";
    md += "\n";
  }
  md += "\n**What each conclusion depends on** (an assumption carries a criterion when the criterion holds under one "
        "of its values and not under another):\n\n";
  for (const ConclusionResult& c : base.conclusions) {
    const std::vector<std::string> axes = conclusion_axes(deps, c.id);
    md += "- **" + c.id + " " + c.title + "**: " +
          (axes.empty() ? std::string("none of the varied assumptions changes a criterion")
                        : "depends on " + joined(axes)) +
          ".\n";
  }
  md += "\nPer criterion (yes / no / n/a under each set, in the order of the table above):\n\n"
        "| conclusion | criterion | the report's | changes under |\n| --- | --- | --- | --- |\n";
  for (const CriterionDependence& d : deps) {
    std::string changes;
    for (std::size_t k = 1; k < d.outcomes.size() && !d.timing; ++k)
      if (d.outcomes[k] != d.outcomes[0] && d.outcomes[k] != "n/a" && d.outcomes[0] != "n/a")
        changes += (changes.empty() ? "" : "; ") + case_name(s.cases[k]) + " (" + d.outcomes[k] + ")";
    std::string text = d.criterion;
    for (std::size_t p = 0; (p = text.find('|', p)) != std::string::npos; p += 2) text.insert(p, "\\");
    md += "| " + d.conclusion_id + " | " + text + " | " + d.outcomes[0] + " | " +
          (d.timing ? "not compared (solve time)" : changes.empty() ? "—" : changes) + " |\n";
  }
  if (s.grid.empty()) return md;
  const GridPoint& best = s.grid[s.closest];
  std::vector<std::size_t> order(s.grid.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return s.grid[a].distance < s.grid[b].distance; });
  double base_distance = kinematic_table_distance(base.rep);
  md += "\n### The assumption set closest to the thesis's kinematic tables\n\n"
        "Tables 6.5.1 and 7.1.2 run the kinematic MPCs on the kinematic plant, where only the road, the horizon, "
        "the rate row and the wheelbase act; the thesis prints zmax 10.3 cm at Hp = 10 against 1.1 cm at Hp = 25 there, where "
        "ours (the report's assumptions) are ";
  const ThesisComparison* b10 = find_comparison(base.rep, "7.1.2", "Hp = 10");
  const ThesisComparison* b25 = find_comparison(base.rep, "7.1.2", "Hp = 25");
  md += (b10 && b25 ? deviation_text(b10->result.indicators.zmax_cm) + " and " + deviation_text(b25->result.indicators.zmax_cm) + " cm"
                    : std::string("not built")) +
        ". A grid over " + std::to_string(s.grid.size()) +
        " assumption sets (corner radius 5, 6, 7, 8, 10 m × easing 1, 2, 3, 4, 6, 9 m × spacing 0.02, 0.045, 0.1 m "
        "× the SRX with the rate row on u0 or without it, or the BMW 320i with it; the 200° angle kept) is scored by the distance of those four "
        "runs from the printed figures: the sum of |Δdz| + |Δzmax| [cm] + 10 |Δudev| [deg], " +
        number_text("%g", kFailedRunDistance) + " for a failed run. The report's assumptions score " +
        number_text("%.1f", base_distance) + ". " + shape_sentence(s) + " The closest five:\n\n"
        "| assumption set | distance | zmax Hp = 10 [cm] | zmax Hp = 25 [cm] | failed |\n| --- | --- | --- | --- | --- |\n";
  for (std::size_t r = 0; r < std::min<std::size_t>(5, order.size()); ++r) {
    const GridPoint& p = s.grid[order[r]];
    md += "| " + p.set.value + " | " + number_text("%.1f", p.distance) + " | " +
          (p.failed ? std::string("—") : deviation_text(p.zmax_hp10_cm)) + " | " + (p.failed ? std::string("—") : deviation_text(p.zmax_hp25_cm)) +
          " | " + std::to_string(p.failed) + " |\n";
  }
  const CompletionCount nb = count_completed(base.rep), nc = count_completed(s.closest_case.rep);
  md += "\n**Every table under the closest set** (" + best.set.value + "). Cells: dz / zmax [cm] / udev [deg]; "
        "completed: the report's assumptions " + std::to_string(nb.ours) + " of " + std::to_string(nb.built) +
        ", the closest set " + std::to_string(nc.ours) + " of " + std::to_string(nc.built) + " (the thesis: " +
        std::to_string(nb.thesis) + ").\n\n"
        "| table | run | thesis | the report's assumptions | closest set |\n| --- | --- | --- | --- | --- |\n";
  for (const ThesisComparison& c : base.rep.runs) {
    md += "| " + c.run->table + " | " + c.run->label + " | " + thesis_cell(*c.run) + " | " + indicators_cell(&c) +
          " | " + indicators_cell(find_comparison(s.closest_case.rep, c.run->table, c.run->label)) + " |\n";
  }
  md += "\nConclusions under the closest set (criteria met of evaluated):\n\n"
        "| conclusion | the report's assumptions | closest set |\n| --- | --- | --- |\n";
  for (std::size_t i = 0; i < base.conclusions.size(); ++i) {
    const ConclusionResult& a = base.conclusions[i];
    const ConclusionResult& b = s.closest_case.conclusions.at(i);
    md += "| " + a.id + " " + a.title + " | " + to_string(a.verdict) + " (" + met_cell(a) + ") | " +
          to_string(b.verdict) + " (" + met_cell(b) + ") |\n";
  }
  return md;
}

std::string thesis_sensitivity_text(const ThesisSensitivity& s) {
  if (s.cases.empty()) return "";
  std::string out = "\nSensitivity to the assumptions (completed of 30; criteria met per conclusion):\n";
  char line[512];
  for (const SensitivityCase& c : s.cases) {
    const CompletionCount n = count_completed(c.rep);
    std::string met;
    for (const ConclusionResult& k : c.conclusions) met += " " + k.id + " " + met_cell(k) + ";";
    std::snprintf(line, sizeof line, "  %-50s %2d  %s\n", case_name(c).c_str(), n.ours, met.c_str());
    out += line;
  }
  const std::vector<CriterionDependence> deps = criterion_dependences(s);
  for (const ConclusionResult& c : s.cases.front().conclusions) {
    const std::vector<std::string> axes = conclusion_axes(deps, c.id);
    out += "  " + c.id + " depends on: " + (axes.empty() ? std::string("none of them") : joined(axes)) + "\n";
  }
  if (!s.grid.empty()) {
    const CompletionCount n = count_completed(s.closest_case.rep);
    out += "  closest to the thesis's kinematic tables (of " + std::to_string(s.grid.size()) + " sets): " +
           s.grid[s.closest].set.value + ", distance " + number_text("%.1f", s.grid[s.closest].distance) +
           " (the report's: " + number_text("%.1f", kinematic_table_distance(s.cases.front().rep)) + "); " +
           std::to_string(n.ours) + " of " + std::to_string(n.built) + " completed under it\n";
  }
  return out;
}

}  // namespace mpcgen::sim
