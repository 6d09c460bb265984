// Which of the reproduction's own assumptions each of the thesis's conclusions depends on
// (`mpcsim --thesis --sensitivity`, docs/thesis-reproduction.md "Sensitivity to the assumptions").
//
// The thesis states neither its corner's geometry, nor its car, nor whether its rate row binds the
// first step, nor its waypoint spacing. Two studies answer what those choices carry:
// - one assumption at a time: the table runs are driven again with one assumption changed, and
//   every criterion of every conclusion is evaluated again; a criterion *depends* on an assumption
//   when it holds under one of that assumption's values and not under another;
// - the closest assumption set: a grid over all of them at once, scored by how far the kinematic
//   tables (6.5.1 and 7.1.2, the kinematic plant, where the car's dynamics play no part) land from
//   the thesis's printed figures; every table is then rerun under the closest set.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "mpcgen/sim/thesis/thesis_report.h"

namespace mpcgen::sim {

struct AssumptionSet {
  std::string axis;   // "corner radius", ...; "" for the report's own assumptions
  std::string value;  // "5 m", ...
  ReproductionSetup setup;
};

// The report's assumptions, then each assumption changed alone (two values per axis where it
// has a range): corner radius, corner angle, easing length, first-step rate row, car (the
// bmw320i vehicle preset, driven by the thesis's controllers generated for it), waypoint spacing.
std::vector<AssumptionSet> one_at_a_time_sets(const ReproductionSetup& baseline);

// The closest-set grid: every combination of radius, easing and spacing, each with the thesis car
// with and without the first-step row and with the second car (whose controllers keep the row).
std::vector<AssumptionSet> closest_set_grid(const ReproductionSetup& baseline);

// "R 7 m, 200°, easing 6 m, row on u0, SRX, 0.045 m": every assumption of a set, briefly.
std::string assumption_summary(const ReproductionSetup& setup);

struct SensitivityCase {
  AssumptionSet set;
  ThesisReproduction rep;  // table runs only (no supplementary, alternative or retuned runs)
  std::vector<ConclusionResult> conclusions;
};

// How far a reproduction's kinematic tables are from the thesis's printed figures: over the four
// runs of Tables 6.5.1 and 7.1.2, |dz - dz_thesis| + |zmax - zmax_thesis| [cm] + 10 |udev -
// udev_thesis| [deg] (a tenth of a degree weighs like a centimetre); a failed run (the thesis's
// four complete) adds kFailedRunDistance.
constexpr double kFailedRunDistance = 100.0;
double kinematic_table_distance(const ThesisReproduction& rep);

struct GridPoint {
  AssumptionSet set;
  double distance = 0.0;
  double zmax_hp10_cm = 0.0, zmax_hp25_cm = 0.0;  // Table 7.1.2's two zmax the thesis contrasts
  int failed = 0;                                  // of the four kinematic runs
};

struct ThesisSensitivity {
  std::vector<SensitivityCase> cases;  // one_at_a_time_sets() order, the report's assumptions first
  std::vector<GridPoint> grid;         // closest_set_grid() order
  std::size_t closest = 0;             // index into grid of the smallest distance (the first on ties)
  SensitivityCase closest_case;        // every table under the closest set
};

// `sets` and `grid` default to one_at_a_time_sets(baseline) and closest_set_grid(baseline).
// `progress`, if given, receives one line per assumption set.
ThesisSensitivity run_thesis_sensitivity(const VariantRegistry& variants, const ReproductionSetup& baseline,
                                         std::ostream* progress = nullptr);
ThesisSensitivity run_thesis_sensitivity(const VariantRegistry& variants, const std::vector<AssumptionSet>& sets,
                                         const std::vector<AssumptionSet>& grid, std::ostream* progress = nullptr);

// A criterion's outcome under each set: "yes", "no", "n/a". Criteria on solve time (their text
// names Tsol) are left out of `axes`: the road does not move them, the machine's load can.
struct CriterionDependence {
  std::string conclusion_id, criterion;
  bool timing = false;
  std::vector<std::string> outcomes;  // per case
  std::vector<std::string> axes;      // the axes under which it changes (first-seen order)
};
std::vector<CriterionDependence> criterion_dependences(const ThesisSensitivity& sensitivity);

// The section of docs/thesis-reproduction.md, and the short form `mpcsim` prints.
std::string thesis_sensitivity_markdown(const ThesisSensitivity& sensitivity);
std::string thesis_sensitivity_text(const ThesisSensitivity& sensitivity);

}  // namespace mpcgen::sim
