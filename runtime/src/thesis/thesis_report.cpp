#include "mpcgen/sim/thesis/thesis_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/report/run_log_csv.h"

namespace mpcgen::sim {

// ---------------------------------------------------------------------------------------------
// Running

const std::vector<SupplementaryRun>& supplementary_runs() {
  using P = PlantKind;
  using S = Strategy;
  using F = ProfileKind;
  static const std::vector<SupplementaryRun> runs = {
      {"S1", "Table 7.1.2 setup, Hp = 10, braking profile", "kin_lat_hp10", P::kKinematic, S::kDecoupled, F::kBraking},
      {"S1", "Table 7.1.2 setup, Hp = 25, braking profile", "kin_lat_hp25", P::kKinematic, S::kDecoupled, F::kBraking},
      {"S1", "Table 7.1.2 setup, Hp = 30, braking profile", "kin_lat_hp30", P::kKinematic, S::kDecoupled, F::kBraking},
      {"S2", "Table 6.5.1 setup (kinematic plant, cruise 10 m/s)", "kin_lat_hp25", P::kKinematic, S::kCruise,
       F::kConstant, 10.0, 0.0},
      {"S2", "Table 7.1.2 setup, Hp = 10", "kin_lat_hp10", P::kKinematic, S::kDecoupled, F::kVmax, 0.0, 0.0},
      {"S2", "Table 7.1.2 setup, Hp = 30", "kin_lat_hp30", P::kKinematic, S::kDecoupled, F::kVmax, 0.0, 0.0},
      {"S2", "Table 7.1.5 setup (dynamic decoupled)", "dyn_lat_hp25", P::kDynamicLinear, S::kDecoupled, F::kVmax,
       0.0, 0.0},
      {"S3", "Table 7.1.3 setup (kinematic decoupled)", "kin_lat_hp25", P::kDynamicLinear, S::kDecoupled, F::kVmax,
       0.0, -1.0, true},
      {"S3", "Table 7.2.2 setup (kinematic coupled)", "kin_coupled_hp25", P::kDynamicLinear, S::kCoupled, F::kVmax,
       0.0, -1.0, true},
      {"S3", "Table 7.3.1 setup, kinematic, 10 m/s", "kin_lat_hp25", P::kDynamicLinear, S::kCruise, F::kConstant,
       10.0, -1.0, true},
      {"S4", "Table 7.1.2 setup, Hp = 10, accelerated stages", "kin_lat_hp10", P::kKinematic, S::kDecoupled,
       F::kVmax, 0.0, -1.0, false, true},
      {"S4", "Table 7.1.2 setup, Hp = 25, accelerated stages", "kin_lat_hp25", P::kKinematic, S::kDecoupled,
       F::kVmax, 0.0, -1.0, false, true},
      {"S4", "Table 7.1.2 setup, Hp = 30, accelerated stages", "kin_lat_hp30", P::kKinematic, S::kDecoupled,
       F::kVmax, 0.0, -1.0, false, true},
  };
  return runs;
}

std::string supplementary_group_title(const std::string& group) {
  if (group == "S1") return "Table 7.1.2's horizons with the braking profile instead of vmax";
  if (group == "S2") return "The sharp corner: no easing curves (`--transition 0`), the curvature steps from 0 to 1/R";
  if (group == "S3") return "Kinematic variants fed the other heading (`--kinematic-heading`)";
  if (group == "S4")
    return "Table 7.1.2's horizons with the stages spaced by the planned acceleration (`--accelerated-stages`, "
           "not in the thesis: stage i at v t + a t²/2, t = i Ts, instead of i v Ts)";
  return group;
}

namespace {

const char* heading_name(KinematicHeading h) { return h == KinematicHeading::kYaw ? "yaw" : "course"; }

RunResult drive(const VariantRegistry& variants, const std::string& variant, const Path& path, PlantKind plant_kind,
                Scenario scenario, const VehicleParams& params) {
  auto controller = variants.create(variant);
  auto plant = make_plant(plant_kind, params);
  scenario.record_log = true;
  return run_closed_loop(path, *plant, *controller, scenario, params);
}

}  // namespace

ThesisReproduction run_thesis_reproduction(const VariantRegistry& variants, const ReproductionSetup& setup,
                                           std::ostream* progress, ReproductionParts parts) {
  ThesisReproduction rep;
  rep.setup = setup;
  const Path path = make_thesis_corner(setup.corner);
  for (const ThesisRun& run : thesis_runs()) {
    if (!parts.tables.empty() && std::find(parts.tables.begin(), parts.tables.end(), run.table) == parts.tables.end())
      continue;
    ThesisComparison c;
    c.run = &run;
    std::string variant = setup.formulation.empty() ? run.variant : alternative_variant(run.variant, setup.formulation);
    if (!variant.empty() && !setup.car.empty()) variant += "_" + setup.car;
    c.built = !variant.empty() && variants.contains(variant);
    if (c.built) {
      Scenario scenario = scenario_for(run, setup.params);
      scenario.kinematic_heading = setup.heading;
      c.result = drive(variants, variant, path, run.plant, scenario, setup.params);
      if (progress) *progress << "Table " << run.table << "  " << indicator_table_row(c.result) << "\n";
    } else if (progress) {
      *progress << "Table " << run.table << "  " << run.variant << ": not built, skipped\n";
    }
    rep.runs.push_back(std::move(c));
  }
  for (const std::string& formulation : alternative_formulations()) {
    if (!parts.alternatives) break;
    for (const ThesisRun& run : thesis_runs()) {
      AlternativeComparison c;
      c.run = &run;
      c.formulation = formulation;
      c.variant = alternative_variant(run.variant, formulation);
      c.built = !c.variant.empty() && variants.contains(c.variant);
      if (c.built) {
        Scenario scenario = scenario_for(run, setup.params);
        scenario.kinematic_heading = setup.heading;
        c.result = drive(variants, c.variant, path, run.plant, scenario, setup.params);
        if (progress) *progress << formulation << " " << run.table << "  " << indicator_table_row(c.result) << "\n";
      }
      rep.alternatives.push_back(std::move(c));
    }
  }
  if (!parts.supplementary) return rep;
  for (const SupplementaryRun& run : supplementary_runs()) {
    SupplementaryComparison c;
    c.run = &run;
    c.built = variants.contains(run.variant);
    c.transition_length = run.transition_length >= 0.0 ? run.transition_length : setup.corner.transition_length;
    c.heading = run.other_heading ? (setup.heading == KinematicHeading::kYaw ? KinematicHeading::kCourse
                                                                             : KinematicHeading::kYaw)
                                  : setup.heading;
    if (c.built) {
      CornerGeometry corner = setup.corner;
      corner.transition_length = c.transition_length;
      Scenario scenario;
      scenario.strategy = run.strategy;
      scenario.profile = run.profile;
      scenario.profile_settings.mu = setup.params.mu;
      scenario.profile_settings.gravity = setup.params.gravity;
      scenario.profile_settings.constant_speed = run.cruise_speed;
      scenario.kinematic_heading = c.heading;
      scenario.accelerated_stages = run.accelerated_stages;
      c.result = drive(variants, run.variant, make_thesis_corner(corner), run.plant, scenario, setup.params);
      if (progress) *progress << run.group << "           " << indicator_table_row(c.result) << "\n";
    }
    rep.supplementary.push_back(std::move(c));
  }
  return rep;
}

const ThesisComparison* find_comparison(const ThesisReproduction& rep, const std::string& table,
                                        const std::string& label) {
  for (const ThesisComparison& c : rep.runs)
    if (c.run->table == table && c.run->label == label) return &c;
  return nullptr;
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

const std::vector<std::string>& alternative_formulations() {
  static const std::vector<std::string> formulations{"robust", "free first step"};
  return formulations;
}

std::string alternative_variant(const std::string& thesis_variant, const std::string& formulation) {
  if (formulation == "robust") {
    // One robust variant per model and strategy: its longer look-ahead replaces the horizons
    // Table 7.1.2 compares.
    if (thesis_variant.rfind("kin_lat_hp", 0) == 0) return "kin_lat_robust";
    if (thesis_variant == "kin_coupled_hp25") return "kin_coupled_robust";
    if (thesis_variant == "dyn_lat_hp25") return "dyn_lat_robust";
    if (thesis_variant == "dyn_coupled_hp25") return "dyn_coupled_robust";
    return "";
  }
  if (formulation == "free first step") return thesis_variant + "_free";
  return "";
}

AlternativeCount count_completed(const ThesisReproduction& rep, const std::string& formulation) {
  AlternativeCount n;
  for (const AlternativeComparison& c : rep.alternatives) {
    if (c.formulation != formulation || !c.built) continue;
    ++n.built;
    if (!c.result.indicators.failure()) ++n.ours;
    if (!c.run->thesis.fails) ++n.thesis;
    n.max_steering_rate_deg_s = std::max(n.max_steering_rate_deg_s, c.result.indicators.max_steering_rate_deg_s);
  }
  return n;
}

CompletionCount count_completed(const ThesisReproduction& rep) {
  CompletionCount n;
  for (const ThesisComparison& c : rep.runs) {
    ++n.total;
    if (!c.built) continue;
    ++n.built;
    if (!c.result.indicators.failure()) ++n.ours;
    if (!c.run->thesis.fails) ++n.thesis;
  }
  return n;
}

const RetunedComparison* find_retuned(const ThesisReproduction& rep, const ThesisRun* run) {
  for (const RetunedComparison& r : rep.retuned)
    if (r.run == run) return &r;
  return nullptr;
}

int highest_completed_speed(const ThesisReproduction& rep, const std::string& model, bool retuned) {
  int best = 0;
  for (int v = 10; v <= 16; ++v) {
    const ThesisComparison* c = find_comparison(rep, "7.3.1", model + ", " + std::to_string(v) + " m/s");
    if (!c) return -1;
    const RetunedComparison* r = retuned ? find_retuned(rep, c->run) : nullptr;
    if (retuned ? !(r && r->built) : !c->built) return -1;
    if ((retuned ? r->result : c->result).indicators.failure()) break;
    best = v;
  }
  return best;
}

RetunedCount count_completed_retuned(const ThesisReproduction& rep) {
  RetunedCount n;
  for (const ThesisComparison& c : rep.runs) {
    const RetunedComparison* r = find_retuned(rep, c.run);
    const bool retuned = r && r->built;
    if (!c.built && !retuned) continue;
    ++n.built;
    const bool completed = !(retuned ? r->result : c.result).indicators.failure();
    if (completed) ++n.ours;
    if (!c.run->thesis.fails) ++n.thesis;
    if (!retuned) continue;
    ++n.retuned;
    if (completed) ++n.retuned_ours;
    if (!c.run->thesis.fails) ++n.retuned_thesis;
  }
  return n;
}

// ---------------------------------------------------------------------------------------------
// Formatting

namespace {

std::string num(double x) { return deviation_text(x); }
// The thesis's figures as printed.
std::string thesis_num(double x) { return thesis_figure_text(x); }

const char* plant_text(PlantKind p) {
  switch (p) {
    case PlantKind::kKinematic: return "kinematic";
    case PlantKind::kDynamicLinear: return "dynamic (linear tyres)";
    case PlantKind::kDynamicPacejka: return "dynamic (Pacejka tyres)";
  }
  return "?";
}

const char* profile_text(ProfileKind p) {
  switch (p) {
    case ProfileKind::kVmax: return "vmax";
    case ProfileKind::kBraking: return "new (braking)";
    case ProfileKind::kConstant: return "constant";
  }
  return "?";
}

// Where and how a run failed, e.g. "left the road at s = 38.2 m".
std::string failure_text(const RunResult& r, double half_width) {
  const Indicators& k = r.indicators;
  if (k.left_road) {
    for (const StepRecord& s : r.log)
      if (std::fabs(s.offset) > half_width) return "left the road at s = " + number_text("%.1f", s.s) + " m";
    return "left the road";
  }
  if (!k.completed) return "did not finish within the time limit";
  if (!k.reentered) return "did not re-enter the path";
  return "";
}

std::string join(const std::set<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

// "plant: kinematic; strategy: decoupled; profile: vmax" over the runs of one table.
std::string table_setup(const ThesisReproduction& rep, const std::string& table) {
  std::set<std::string> plants, strategies, profiles;
  double vmin = 1e9, vmax = 0;
  for (const ThesisComparison& c : rep.runs) {
    if (c.run->table != table) continue;
    plants.insert(plant_text(c.run->plant));
    strategies.insert(to_string(c.run->strategy));
    if (c.run->strategy == Strategy::kCruise) {
      vmin = std::min(vmin, c.run->cruise_speed);
      vmax = std::max(vmax, c.run->cruise_speed);
    } else {
      profiles.insert(profile_text(c.run->profile));
    }
  }
  if (vmax > 0)
    profiles.insert(vmin == vmax ? "constant " + number_text("%g", vmin) + " m/s"
                                 : "constant " + number_text("%g", vmin) + "-" + number_text("%g", vmax) + " m/s");
  return "plant " + join(plants) + "; strategy " + join(strategies) + "; speed " + join(profiles);
}

std::vector<std::string> tables_in_order(const ThesisReproduction& rep) {
  std::vector<std::string> tables;
  for (const ThesisComparison& c : rep.runs)
    if (tables.empty() || tables.back() != c.run->table) tables.push_back(c.run->table);
  return tables;
}

struct RowCells {
  std::string dz, zmax, udev, tsol, thesis_tsol, result;
};

RowCells row_cells(const ThesisRun& run, bool built, const RunResult& result, double half_width, bool markdown) {
  RowCells cells;
  const ThesisFigures& t = run.thesis;
  auto paired = [&](double ours, bool ours_fails, double thesis) {
    return (ours_fails ? std::string("Fails") : num(ours)) + " (" + (t.fails ? "Fails" : thesis_num(thesis)) + ")";
  };
  cells.thesis_tsol = t.fails ? "Fails" : thesis_num(t.tsol_ms);
  if (!built) {
    cells.dz = cells.zmax = cells.udev = cells.tsol = "not built";
    cells.result = "not built";
    return cells;
  }
  const Indicators& k = result.indicators;
  const bool fails = k.failure();
  cells.dz = paired(k.dz_cm, fails, t.dz_cm);
  cells.zmax = paired(k.zmax_cm, fails, t.zmax_cm);
  cells.udev = paired(k.udev_deg, fails, t.udev_deg);
  cells.tsol = number_text("%.1f", k.tsol.mean_us) + " / " + number_text("%.1f", k.tsol.median_us) + " / " + number_text("%.1f", k.tsol.p99_us);
  const std::string ours = fails ? (markdown ? "**Fails**: " : "Fails: ") + failure_text(result, half_width)
                                 : std::string("completed");
  cells.result = ours + " (" + (t.fails ? "Fails" : "completed") + ")";
  return cells;
}

RowCells row_cells(const ThesisComparison& c, double half_width, bool markdown) {
  return row_cells(*c.run, c.built, c.result, half_width, markdown);
}

std::string upto_text(int v) { return v < 0 ? "not built" : v == 0 ? "none" : "up to " + std::to_string(v) + " m/s"; }

// "kinematic up to 13 m/s, dynamic up to 15 m/s" under retuning.
std::string retuned_speeds_text(const ThesisReproduction& rep) {
  return "kinematic " + upto_text(highest_completed_speed(rep, "kinematic", true)) + ", dynamic " +
         upto_text(highest_completed_speed(rep, "dynamic", true));
}

std::string verdict_cell(const ConclusionResult& c) {
  return std::string(to_string(c.verdict)) + " (" + std::to_string(c.met) + " of " + std::to_string(c.evaluated) +
         " criteria)";
}

// Table cells may not contain a bare '|'.
std::string cell_text(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

std::string criterion_mark(bool evaluated, bool holds) { return !evaluated ? "n/a" : holds ? "yes" : "**no**"; }

std::string supplementary_outcome(const SupplementaryComparison& s, double half_width) {
  if (!s.built) return "not built";
  const Indicators& k = s.result.indicators;
  if (k.failure()) return "**Fails**: " + failure_text(s.result, half_width);
  return "completed";
}

struct GroupOutcome {
  int runs = 0, failed = 0, failed_on_kinematic_plant = 0;
};

GroupOutcome group_outcome(const ThesisReproduction& rep, const std::string& group) {
  GroupOutcome g;
  for (const SupplementaryComparison& s : rep.supplementary) {
    if (s.run->group != group || !s.built) continue;
    ++g.runs;
    if (!s.result.indicators.failure()) continue;
    ++g.failed;
    if (s.run->plant == PlantKind::kKinematic) ++g.failed_on_kinematic_plant;
  }
  return g;
}

std::string other_heading_outcome(const ThesisReproduction& rep) {
  const GroupOutcome s3 = group_outcome(rep, "S3");
  if (s3.runs == 0) return "";
  const char* other = rep.setup.heading == KinematicHeading::kCourse ? "the yaw angle and vx" : "the course angle";
  return std::string(" Fed ") + other + " instead (supplementary runs S3), " + std::to_string(s3.failed) + " of " +
         std::to_string(s3.runs) + " of their runs on the dynamic plant fail.";
}

// The thesis's configurations under the alternative formulations, beside the thesis formulation.
std::string alternatives_markdown(const ThesisReproduction& rep, double half_width) {
  bool any = false;
  for (const AlternativeComparison& a : rep.alternatives) any = any || a.built;
  if (!any) return "";
  std::string md =
      "\n## The same configurations under other formulations\n\n"
      "Which assumption carries which result: every configuration above is driven again by the counterpart of "
      "its variant under two formulations the thesis does not state. **robust** "
      "(`examples/robust/`, [docs/robustness.md](robustness.md)): the same model, weights and limits, 25 stages "
      "that look 1.05 s ahead (5 of 10 ms, 20 of 50 ms) instead of 0.25 s (`kin_coupled_robust` holds the "
      "inputs of its last 16 stages in pairs), the 40 deg/s steering-rate row on the first step kept. **free first step** (`examples/free_first_step/`): the thesis formulation without "
      "the rate row between u_0 and the input applied last period, as CVXGEN formulations often state it; "
      "the rate limit then binds only inside the plan, and the steering applied to the car may move faster. "
      "Cells: result, zmax [cm], fastest applied steering [deg/s].\n\n"
      "| table | run | thesis | thesis formulation |";
  for (const std::string& f : alternative_formulations()) md += " " + f + " |";
  md += "\n| --- | --- | --- | --- |";
  for (std::size_t i = 0; i < alternative_formulations().size(); ++i) md += " --- |";
  md += "\n";
  auto cell = [half_width](bool built, const RunResult& r) -> std::string {
    if (!built) return "not built";
    const Indicators& k = r.indicators;
    return std::string(k.failure() ? "**fails** (" + failure_text(r, half_width) + ")" : "completes") + ", " +
           num(k.zmax_cm) + ", " + number_text("%.0f", k.max_steering_rate_deg_s);
  };
  for (const ThesisComparison& c : rep.runs) {
    md += "| " + c.run->table + " | " + c.run->label + " | " + (c.run->thesis.fails ? "fails" : "completes") + " | " +
          cell(c.built, c.result) + " |";
    for (const std::string& f : alternative_formulations()) {
      const AlternativeComparison* found = nullptr;
      for (const AlternativeComparison& a : rep.alternatives)
        if (a.run == c.run && a.formulation == f) found = &a;
      md += " " + (found ? (found->variant.empty() ? std::string("—") : "`" + found->variant + "`: " +
                                                                          cell(found->built, found->result))
                         : std::string("—")) +
            " |";
    }
    md += "\n";
  }
  const CompletionCount n = count_completed(rep);
  md += "\nCompleted: thesis formulation " + std::to_string(n.ours) + " of " + std::to_string(n.built);
  for (const std::string& f : alternative_formulations()) {
    const AlternativeCount a = count_completed(rep, f);
    if (a.built == 0) continue;
    md += "; " + f + " " + std::to_string(a.ours) + " of " + std::to_string(a.built) + ", applied steering up to " +
          number_text("%.0f", a.max_steering_rate_deg_s) + " deg/s";
  }
  md += " (the thesis: " + std::to_string(n.thesis) + " of " + std::to_string(n.built) + ").\n";
  return md;
}

// Table 7.3.1 again, each controller retuned for its speed.
std::string retuned_markdown(const ThesisReproduction& rep, double half_width) {
  if (rep.retuned.empty()) return "";
  const RetunedCount n = count_completed_retuned(rep);
  std::string md =
      "\n### Table 7.3.1 retuned per speed\n\nThe thesis's protocol for this test: each controller \"tuned "
      "individually for each speed in order to optimize the path following without penalizing e.g. jerking in "
      "steering angles or tyre slip\". Each run is driven by the run-time counterpart of its variant "
      "(`examples/runtime_data/`, the same problem with Q, R, P and the tube's penalties given at solve time) "
      "with the weights `mpcsim tune` found for that run alone (`runtime/thesis/retune/<run>.yaml`: failures "
      "first, then zmax + dz + 0.1 udev; the limits, the 40°/s steering rate included, unchanged), checked in "
      "as `" + rep.retuned_dir + "/<run>.weights.yaml` and regenerated by `runtime/thesis/retune.sh` "
      "([simulator.md](simulator.md#table-731-retuned)). Completed: " + std::to_string(n.retuned_ours) + " of " +
      std::to_string(n.retuned) + " (one tuning: ";
  int one_tuning = 0;
  for (const RetunedComparison& r : rep.retuned) {
    const ThesisComparison* c = find_comparison(rep, r.run->table, r.run->label);
    if (c && c->built && !c->result.indicators.failure()) ++one_tuning;
  }
  md += std::to_string(one_tuning) + ", the thesis: " + std::to_string(n.retuned_thesis) + "); " +
        retuned_speeds_text(rep) + " (the thesis: kinematic up to 14 m/s, dynamic up to 15 m/s).\n\n"
        "| run | variant | weights | dz [cm] | zmax [cm] | udev [deg] | Tsol ours [us] mean / median / p99 | "
        "Tsol thesis [ms] | result |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const RetunedComparison& t : rep.retuned) {
    const RowCells r = row_cells(*t.run, t.built, t.result, half_width, true);
    md += "| " + t.run->label + " | `" + t.variant + "` | `" + t.weights_file + "` | " + r.dz + " | " + r.zmax +
          " | " + r.udev + " | " + r.tsol + " | " + r.thesis_tsol + " | " + r.result + " |\n";
  }
  return md;
}

}  // namespace

std::string thesis_summary_line(const ThesisReproduction& rep, const std::vector<ConclusionResult>& conclusions) {
  const CompletionCount n = count_completed(rep);
  int confirmed = 0, partly = 0, not_confirmed = 0, not_evaluated = 0;
  for (const ConclusionResult& c : conclusions) {
    if (c.verdict == Verdict::kConfirmed) ++confirmed;
    if (c.verdict == Verdict::kPartlyConfirmed) ++partly;
    if (c.verdict == Verdict::kNotConfirmed) ++not_confirmed;
    if (c.verdict == Verdict::kNotEvaluated) ++not_evaluated;
  }
  std::string line = std::to_string(n.ours) + " of " + std::to_string(n.built) +
                     " thesis configurations completed the corner (thesis: " + std::to_string(n.thesis) + " of " +
                     std::to_string(n.built) + ")";
  if (n.built < n.total) line += ", " + std::to_string(n.total - n.built) + " not built";
  const RetunedCount r = count_completed_retuned(rep);
  if (r.retuned > 0)
    line += "; with Table 7.3.1 retuned per speed: " + std::to_string(r.ours) + " of " + std::to_string(r.built) +
            " (7.3.1: " + std::to_string(r.retuned_ours) + " of " + std::to_string(r.retuned) + ", thesis " +
            std::to_string(r.retuned_thesis) + "; " + retuned_speeds_text(rep) +
            ", thesis kinematic up to 14 m/s, dynamic up to 15 m/s)";
  for (const std::string& formulation : alternative_formulations()) {
    const AlternativeCount a = count_completed(rep, formulation);
    if (a.built == 0) continue;
    line += "; " + formulation + ": " + std::to_string(a.ours) + " of " + std::to_string(a.built) +
            " (applied steering up to " + number_text("%.0f", a.max_steering_rate_deg_s) + " deg/s)";
  }
  line += "; conclusions: " + std::to_string(confirmed) + " confirmed, " + std::to_string(partly) +
          " partly confirmed, " + std::to_string(not_confirmed) + " not confirmed";
  if (not_evaluated) line += ", " + std::to_string(not_evaluated) + " not evaluated";
  return line;
}

std::string thesis_reproduction_text(const ThesisReproduction& rep, const std::vector<ConclusionResult>& conclusions) {
  const double half = 0.5 * rep.setup.corner.width;
  std::string out;
  char line[1024];
  for (const std::string& table : tables_in_order(rep)) {
    out += "\nTable " + table + ": " + thesis_table_caption(table) + "\n  [" + table_setup(rep, table) +
           "; cells: ours (thesis)]\n";
    std::snprintf(line, sizeof line, "  %-36s %-17s %-15s %-15s %-15s %-24s %-9s %s\n", "run", "variant", "dz [cm]",
                  "zmax [cm]", "udev [deg]", "Tsol mean/med/p99 [us]", "thesis ms", "result");
    out += line;
    for (const ThesisComparison& c : rep.runs) {
      if (c.run->table != table) continue;
      const RowCells r = row_cells(c, half, false);
      std::snprintf(line, sizeof line, "  %-36s %-17s %-15s %-15s %-15s %-24s %-9s %s\n", c.run->label.c_str(),
                    c.run->variant.c_str(), r.dz.c_str(), r.zmax.c_str(), r.udev.c_str(), r.tsol.c_str(),
                    r.thesis_tsol.c_str(), r.result.c_str());
      out += line;
    }
    bool retuned_header = false;
    for (const ThesisComparison& c : rep.runs) {
      const RetunedComparison* t = c.run->table == table ? find_retuned(rep, c.run) : nullptr;
      if (!t) continue;
      if (!retuned_header) {
        out += "  retuned per speed (weights: " + rep.retuned_dir + "/):\n";
        retuned_header = true;
      }
      const RowCells r = row_cells(*c.run, t->built, t->result, half, false);
      std::snprintf(line, sizeof line, "  %-36s %-21s %-15s %-15s %-15s %-24s %-9s %s\n", c.run->label.c_str(),
                    t->variant.c_str(), r.dz.c_str(), r.zmax.c_str(), r.udev.c_str(), r.tsol.c_str(),
                    r.thesis_tsol.c_str(), r.result.c_str());
      out += line;
    }
  }
  out += "\nThe thesis's conclusions against our runs:\n";
  for (const ConclusionResult& c : conclusions) {
    std::snprintf(line, sizeof line, "  %-6s %-36s %s\n", c.id.c_str(), c.title.c_str(), verdict_cell(c).c_str());
    out += line;
    for (const CriterionResult& k : c.criteria) {
      std::snprintf(line, sizeof line, "           [%s] %s\n", !k.evaluated ? "n/a" : k.holds ? "yes" : "no ",
                    k.text.c_str());
      out += line;
    }
  }
  return out;
}

std::string thesis_reproduction_markdown(const ThesisReproduction& rep,
                                         const std::vector<ConclusionResult>& conclusions,
                                         const ReportContext& context) {
  const ReproductionSetup& setup = rep.setup;
  const VehicleParams& p = setup.params;
  const CornerGeometry& g = setup.corner;
  const double half = 0.5 * g.width;
  const Path path = make_thesis_corner(g);
  std::string md;

  md += "# Thesis reproduction: Olsson (KTH 2015), Tables 6.5.1 to 7.4.1\n\n";
  md += "Produced by `" + context.command +
        "`, run from the repository root (the binary is `build/runtime/mpcsim` after the README's build). "
        "Do not edit by hand: rerun the command. The file holds no timestamps; rerunning it on the same machine "
        "changes only the timing figures (Tsol).\n\n";
  md += "C. Olsson, *Model Complexity and Coupling of Longitudinal and Lateral Control in Autonomous Vehicles "
        "Using Model Predictive Control*, KTH, 2015 (chapters 6 to 8). Every configuration of its result tables "
        "is driven in closed loop with the generated solvers of this repository; the verdicts on its "
        "conclusions below are computed from the measured numbers by `evaluate_thesis_conclusions` "
        "(`runtime/src/thesis/thesis_conclusions.cpp`) with the criteria stated next to them.\n\n";
  md += "**Summary:** " + thesis_summary_line(rep, conclusions) + ".\n\n";

  // Verdicts.
  md += "## The thesis's conclusions\n\n";
  md += "| | conclusion | verdict |\n| --- | --- | --- |\n";
  for (const ConclusionResult& c : conclusions)
    md += "| " + c.id + " | [" + c.title + "](#" + "conclusion-" + c.id + ") | **" + to_string(c.verdict) +
          "** (" + std::to_string(c.met) + " of " + std::to_string(c.evaluated) + " criteria) |\n";
  md += "\nDetails, criteria and the reasons where our runs differ: [below](#verdicts-in-detail).\n\n";

  // Tables.
  md += "## Tables\n\n";
  md += "Cells read **ours (thesis)**. dz = mean lateral deviation per waypoint, zmax = largest lateral "
        "deviation, udev = mean |steering - steering reference|; a run *Fails* when it leaves the 2 m road, "
        "does not finish, or does not re-enter the path after the corner (the thesis gives no numbers for its "
        "failed runs, and ours are not meaningful: the car is off the road). Tsol: ours is the whole controller "
        "step (waypoints, references, PI, linearisation, condensing, QP) in **microseconds**, as mean / median / "
        "99th percentile; the thesis's is the mean in **milliseconds** of MATLAB + CVXGEN (see "
        "[timing](#timing)).\n";
  for (const std::string& table : tables_in_order(rep)) {
    md += "\n### Table " + table + "\n\n*" + thesis_table_caption(table) + "* — " + table_setup(rep, table) + ".";
    if (table == "6.5.1") md += " The thesis compares three solvers; its row here is the one it chose, CVXGEN MPC (ours: the generated solver).";
    if (table == "7.3.1")
      md += rep.retuned.empty()
                ? " The thesis retuned its controllers for each speed for this test; ours keep one tuning."
                : " The thesis retuned its controllers for each speed for this test; this table keeps one tuning, "
                  "the [next one](#table-731-retuned-per-speed) retunes per speed.";
    md += "\n\n| run | variant | dz [cm] | zmax [cm] | udev [deg] | Tsol ours [us] mean / median / p99 | "
          "Tsol thesis [ms] | result |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const ThesisComparison& c : rep.runs) {
      if (c.run->table != table) continue;
      const RowCells r = row_cells(c, half, true);
      md += "| " + c.run->label + " | `" + c.run->variant + "` | " + r.dz + " | " + r.zmax + " | " + r.udev + " | " +
            r.tsol + " | " + r.thesis_tsol + " | " + r.result + " |\n";
    }
    if (table == "7.3.1") md += retuned_markdown(rep, half);
  }

  md += alternatives_markdown(rep, half);

  // Plots.
  if (!context.plots.empty()) {
    md += "\n## Plots\n\nA few representative runs, in the style of the thesis's figures: the road with its "
          "edges and the driven path, speed and its reference, steering and its reference (the reference "
          "input of find_input) against the distance along the road.\n";
    for (const ThesisComparison& c : rep.runs) {
      const auto it = context.plots.find(c.run);
      if (it == context.plots.end()) continue;
      md += "\n### Table " + c.run->table + ", " + c.run->label + "\n\n`" + c.run->variant + "`, " +
            plant_text(c.run->plant) + " plant, " + to_string(c.run->strategy) + ", " +
            (c.run->strategy == Strategy::kCruise ? "constant " + number_text("%g", c.run->cruise_speed) + " m/s"
                                                  : std::string(profile_text(c.run->profile))) +
            ": " + (c.built && c.result.indicators.failure() ? failure_text(c.result, half) : "completed") + ".\n\n";
      for (const std::string& link : it->second) {
        std::string name = link.substr(link.find_last_of('/') + 1);
        md += "![" + name + "](" + link + ")\n";
      }
    }
  }

  // Verdicts in detail.
  md += "\n## Verdicts in detail\n\n";
  md += "Each conclusion is split into criteria with stated thresholds. A criterion is evaluated on our runs "
        "and, to check that it encodes the thesis fairly, on the thesis's own figures. Verdict: *confirmed* when "
        "every criterion holds on our runs, *partly confirmed* when some do, *not confirmed* when none does. "
        "Timing criteria compare our median Tsol between configurations (robust to the scheduler), and the "
        "mean (the thesis's definition) against Ts.\n";
  for (const ConclusionResult& c : conclusions) {
    md += "\n<a id=\"conclusion-" + c.id + "\"></a>\n### " + c.id + " " + c.title + ": " + to_string(c.verdict) +
          "\n\n> Thesis: " + c.claim + "\n\n";
    md += "| criterion | ours | met | thesis's figures | met |\n| --- | --- | --- | --- | --- |\n";
    for (const CriterionResult& k : c.criteria)
      md += "| " + cell_text(k.text) + " | " + cell_text(k.evidence) + " | " + criterion_mark(k.evaluated, k.holds) +
            " | " + cell_text(k.thesis_evidence) + " | " + criterion_mark(k.thesis_evaluated, k.thesis_holds) + " |\n";
    // One item per distinct explanation, naming every criterion it explains.
    std::vector<std::pair<std::string, std::string>> items;  // criteria, explanation
    for (const CriterionResult& k : c.criteria) {
      if (!k.evaluated || k.holds || k.why_not.empty()) continue;
      auto it = std::find_if(items.begin(), items.end(), [&](const auto& i) { return i.second == k.why_not; });
      if (it != items.end()) it->first += "; *" + k.text + "*";
      else items.push_back({"*" + k.text + "*", k.why_not});
    }
    if (!items.empty()) md += "\nWhere and why our runs differ:\n\n";
    for (const auto& [names, why] : items) md += "- " + names + ": " + why + "\n";
  }

  // Supplementary runs.
  if (!rep.supplementary.empty()) {
    md += "\n## Supplementary runs\n\nRuns outside the thesis's tables that the explanations above rest on "
          "(same indicators; Tsol omitted).\n";
    std::string group;
    for (const SupplementaryComparison& s : rep.supplementary) {
      if (s.run->group != group) {
        group = s.run->group;
        md += "\n**" + group + ".** " + supplementary_group_title(group) +
              "\n\n| run | variant | corner easing [m] | kinematic heading | dz [cm] | zmax [cm] | udev [deg] | "
              "result |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
      }
      const bool kinematic_variant = s.run->variant.rfind("kin_", 0) == 0;
      md += "| " + s.run->label + " | `" + s.run->variant + "` | " + number_text("%g", s.transition_length) + " | " +
            (kinematic_variant ? heading_name(s.heading) : "-") + " | ";
      if (!s.built || s.result.indicators.failure()) {
        md += "- | - | - | " + supplementary_outcome(s, half) + " |\n";
      } else {
        const Indicators& k = s.result.indicators;
        md += num(k.dz_cm) + " | " + num(k.zmax_cm) + " | " + num(k.udev_deg) + " | completed |\n";
      }
    }
  }

  // Assumptions.
  char buf[4096];
  md += context.sensitivity_section;
  md += "\n## Assumptions\n\nThe thesis gives neither vehicle parameters nor the corner's geometry; these are "
        "ours (details in [simulator.md](simulator.md)).\n\n";
  std::snprintf(buf, sizeof buf,
                "- **Vehicle**: Cadillac SRX from M. Althoff and J. M. Dolan, \"Online Verification of Automated Road "
                "Vehicles Using Reachability Analysis\", IEEE Trans. Robotics 30(4), 2014: m = %.0f kg, "
                "Iz = %.0f kg m², lf = %.3f m, lr = %.3f m (L = %.3f m), cornering stiffness Cf = %.3g N/rad, "
                "Cr = %.3g N/rad per axle; understeer gradient %.3g rad/(m/s²). Road friction μ = %.2f, "
                "g = %.2f m/s².\n",
                p.mass, p.yaw_inertia, p.lf, p.lr, p.wheelbase(), p.cf, p.cr, p.understeer_gradient(), p.mu, p.gravity);
  md += buf;
  const double v_corner = std::sqrt(p.mu * p.gravity * g.radius);
  const double delta_corner = std::atan(p.wheelbase() / g.radius) * 180.0 / M_PI;
  std::snprintf(buf, sizeof buf,
                "- **Corner** (thesis 6.3 gives a 30 m straight, a corner of more than 180°, a 30 m straight, a 2 m "
                "road and about 7 m/s inside): %.0f m straight, a left corner of R = %.1f m turning %.0f°, "
                "%.0f m straight, road %.0f m wide; %.1f m long, %zu waypoints %.3f m apart (the thesis: about "
                "2000). R = %.1f m makes the curvature speed limit sqrt(μ g R) = %.2f m/s.",
                g.straight_in, g.radius, g.angle_deg, g.straight_out, g.width, path.length(), path.size(), g.spacing,
                g.radius, v_corner);
  md += buf;
  if (g.transition_length > 0.0) {
    std::snprintf(buf, sizeof buf,
                  " The arc is entered and left through **%.1f m easing curves** (clothoids: the curvature ramps "
                  "linearly from 0 to 1/R), an assumption of ours: with the thesis's steering-rate limit of 40°/s, "
                  "steering from 0 to atan(L/R) = %.1f° takes %.2f s, %.1f m at 10 m/s, while an Hp = 25 horizon "
                  "previews 0.25 s, so no controller can follow a curvature step.",
                  g.transition_length, delta_corner, delta_corner / 40.0, 10.0 * delta_corner / 40.0);
    md += buf;
  } else {
    md += " **No easing curves** (`--transition 0`): the curvature steps from 0 to 1/R.";
  }
  {
    const GroupOutcome s2 = group_outcome(rep, "S2");
    if (s2.runs > 0) {
      md += " On the sharp corner (`--transition 0`, supplementary runs S2) " + std::to_string(s2.failed) + " of " +
            std::to_string(s2.runs) + " runs fail";
      if (s2.failed_on_kinematic_plant > 0)
        md += ", even kinematic MPCs on the kinematic plant: the steering cannot keep up with the curvature step "
              "at 40°/s, the car runs wide and overshoots while correcting";
      md += ".";
    }
  }
  md += "\n";
  const SpeedProfileSettings sp;
  std::snprintf(buf, sizeof buf,
                "- **Speed profiles** (thesis 5.7): *vmax* = min(sqrt(μ g / ρ), %.0f m/s) per waypoint with the "
                "three-point curvature ρ of eq. 5.7.2; *new* (eq. 5.7.3) holds each corner's minimum speed from where "
                "the road starts to bend to where it straightens, brakes into it at %.1f m/s² (the thesis's safe "
                "limit) and accelerates out at %.1f m/s² (\"gently\"). Longitudinal PI (decoupled, cruise): KP = %.0f, "
                "KI = %.0f, a in [%.0f, %.0f] m/s², conditional-integration anti-windup.\n",
                sp.v_cap, sp.brake_decel, sp.exit_accel, PiSettings{}.kp, PiSettings{}.ki, PiSettings{}.a_min,
                PiSettings{}.a_max);
  md += buf;
  md += "- **Plant**: the thesis's \"dynamic model\" is the bicycle of thesis 4.2.1 with linear tyres (no friction "
        "limit); the kinematic plant is thesis 4.1.1. Both are integrated with classic RK4 on sub-steps of at most "
        "1 ms, the command held over each 10 ms period, so no controller is judged on its own discretisation "
        "error.\n";
  md += "- **Controllers**: the generated variants of `examples/thesis/*.yaml` with the thesis's tunings and limits "
        "(Tables 7.1.1, 7.1.4, 7.2.1, 7.2.3: Ts = 10 ms, steering rate 40°/s), one tuning for all speeds" +
        std::string(rep.retuned.empty() ? "" : " (and, in the second Table 7.3.1, the weights retuned per speed)") +
        ". "
        "References (find_input): positions and headings of the waypoints found by Algorithm 1, stage i at "
        "i v Ts along the road; steering reference atan(L κ) for the kinematic variants, steady-state cornering of "
        "the linear bicycle for the dynamic ones.\n";
  md += std::string("- **Kinematic variants on the dynamic plant** get ") +
        (setup.heading == KinematicHeading::kCourse
             ? "the **course angle** ψ + atan(vy/vx) as their heading and the total speed as v "
               "(`--kinematic-heading course`, the default): the kinematic model has no slip, its heading is the "
               "direction its point travels in, and that is the course angle, not the yaw angle, of a car that "
               "slips." + other_heading_outcome(rep)
             : "the **yaw angle** and vx (`--kinematic-heading yaw`), the plant's own states; the default is the "
               "course angle." + other_heading_outcome(rep)) +
        "\n";

  md += "\n## Timing\n\n";
  md += "Tsol was measured on the machine that ran the command" +
        (context.machine.empty() ? std::string() : " (" + context.machine + ")") +
        ", with `std::chrono::steady_clock` around the whole controller step. That machine may have been running "
        "other jobs: steps preempted by the scheduler show up in the maximum and pull the mean up, so the "
        "median and the 99th percentile are the robust figures, and only they are compared between "
        "configurations. The thesis's Tsol is MATLAB + CVXGEN on a 2015 PC; the two are not comparable in "
        "absolute terms, and the thesis's real-time argument (Tsol <= Ts = 10 ms) is not a constraint here.\n";
  return md;
}

}  // namespace mpcgen::sim
