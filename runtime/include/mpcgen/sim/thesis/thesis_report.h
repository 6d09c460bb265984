// The thesis reproduction (`mpcsim --thesis`): runs every configuration of the thesis's result
// tables this build has a variant for, plus a few supplementary runs the explanations of the
// verdicts rest on, and formats ours beside the thesis's figures: text tables for the terminal
// and docs/thesis-reproduction.md.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/thesis/thesis_runs.h"
#include "mpcgen/sim/control/variant_registry.h"

namespace mpcgen::sim {

// What every run of the reproduction shares beyond its ThesisRun.
struct ReproductionSetup {
  VehicleParams params;  // the car: plant, references and speed profile
  CornerGeometry corner;
  KinematicHeading heading = KinematicHeading::kCourse;
  // "": the thesis's car, whose controllers are the thesis's variants. Else the vehicle preset
  // `params` holds (e.g. "bmw320i"): every run drives the counterpart made for it, "<variant>_<car>".
  std::string car;
  // "": the thesis's variants; an alternative formulation ("free first step"): every table run
  // drives its counterpart (alternative_variant) instead.
  std::string formulation;
};

// Which parts run_thesis_reproduction runs besides the table runs.
struct ReproductionParts {
  bool alternatives = true;
  bool supplementary = true;
  std::vector<std::string> tables;  // the table runs of these tables only ("7.1.2", ...); empty: all
};

struct ThesisComparison {
  const ThesisRun* run = nullptr;
  bool built = false;  // false: the variant is not in this build, `result` is empty
  RunResult result;    // with its per-step log
};

// A run outside the thesis's tables that an explanation of a verdict rests on (the horizons with
// the braking profile or with accelerated stages, the sharp corner, the other kinematic heading).
struct SupplementaryRun {
  std::string group;  // "S1" .. "S4"
  std::string label;
  std::string variant;
  PlantKind plant = PlantKind::kDynamicLinear;
  Strategy strategy = Strategy::kDecoupled;
  ProfileKind profile = ProfileKind::kVmax;
  double cruise_speed = 0.0;
  double transition_length = -1.0;  // >= 0: corner clothoid length; < 0: the setup's corner
  bool other_heading = false;       // kinematic variants get the heading the table runs do not use
  bool accelerated_stages = false;  // Scenario::accelerated_stages
};
const std::vector<SupplementaryRun>& supplementary_runs();
std::string supplementary_group_title(const std::string& group);

struct SupplementaryComparison {
  const SupplementaryRun* run = nullptr;
  bool built = false;
  double transition_length = 0.0;  // of the corner it drove
  KinematicHeading heading = KinematicHeading::kCourse;
  RunResult result;
};

// A thesis configuration driven by the counterpart of its variant under another formulation,
// so the report shows which assumption carries which result: "robust" (examples/robust/: the same
// model, weights and limits over 25 stages that look 1.05 s ahead) and "free first step"
// (examples/free_first_step/: no rate row between u_0 and the applied input, as CVXGEN
// formulations often state it, so the applied steering may move faster than the limit).
struct AlternativeComparison {
  const ThesisRun* run = nullptr;
  std::string formulation;  // "robust" or "free first step"
  std::string variant;      // the counterpart's name
  bool built = false;       // the counterpart is in this build
  RunResult result;
};
// The counterpart of a thesis variant under a formulation ("" when there is none).
std::string alternative_variant(const std::string& thesis_variant, const std::string& formulation);
const std::vector<std::string>& alternative_formulations();

// A run of Table 7.3.1 under the thesis's protocol: its controller retuned for its speed, driven by
// the run-time counterpart of its variant with checked-in weights (tune::run_retuned_table).
struct RetunedComparison {
  const ThesisRun* run = nullptr;
  std::string variant;       // the counterpart, e.g. kin_lat_hp25_runtime
  std::string weights_file;  // its file name in ThesisReproduction::retuned_dir
  bool built = false;        // the counterpart is in this build
  RunResult result;          // with its per-step log
};

struct ThesisReproduction {
  ReproductionSetup setup;
  std::vector<ThesisComparison> runs;                   // thesis_runs() order
  std::vector<SupplementaryComparison> supplementary;  // supplementary_runs() order
  std::vector<AlternativeComparison> alternatives;     // per formulation, thesis_runs() order
  std::vector<RetunedComparison> retuned;              // Table 7.3.1 retuned per speed; empty: not run
  std::string retuned_dir;                             // where their weights are, as the report names it
};

// `progress`, if given, receives one line per finished run.
ThesisReproduction run_thesis_reproduction(const VariantRegistry& variants, const ReproductionSetup& setup,
                                           std::ostream* progress = nullptr, ReproductionParts parts = {});

const ThesisComparison* find_comparison(const ThesisReproduction& rep, const std::string& table,
                                        const std::string& label);

// A file-name-safe identifier of a run, e.g. "table_7_3_1_kinematic_10_m_s".
std::string thesis_run_slug(const ThesisRun& run);

// Configurations that completed the corner (on the road, finished, re-entered), ours and the
// thesis's, over the runs this build has the variant for.
struct CompletionCount {
  int built = 0, total = 0, ours = 0, thesis = 0;
};
CompletionCount count_completed(const ThesisReproduction& rep);
// The same count with every retuned run (rep.retuned) in place of its one-tuning run; `retuned`
// and `retuned_ours` count the retuned runs alone.
struct RetunedCount {
  int built = 0, ours = 0, thesis = 0;
  int retuned = 0, retuned_ours = 0, retuned_thesis = 0;
};
RetunedCount count_completed_retuned(const ThesisReproduction& rep);
const RetunedComparison* find_retuned(const ThesisReproduction& rep, const ThesisRun* run);
// Highest speed of Table 7.3.1 up to which every speed from 10 m/s completes for `model`
// ("kinematic" or "dynamic"), one tuning or retuned; 0: not even 10 m/s; -1: a run is not built.
int highest_completed_speed(const ThesisReproduction& rep, const std::string& model, bool retuned);
// The same count for one alternative formulation (`thesis` stays the thesis's count over the
// runs whose counterpart is built), with the fastest applied steering over its runs.
struct AlternativeCount {
  int built = 0, ours = 0, thesis = 0;
  double max_steering_rate_deg_s = 0.0;
};
AlternativeCount count_completed(const ThesisReproduction& rep, const std::string& formulation);

// The thesis's conclusions (chapter 8, and those drawn from Tables 7.1.2 and 7.3.1) checked
// against the measured numbers (thesis_conclusions.cpp). Each conclusion is broken into criteria
// with stated thresholds; every criterion is evaluated on our runs and, as a check that it
// encodes the thesis fairly, on the thesis's own figures.
enum class Verdict { kConfirmed, kPartlyConfirmed, kNotConfirmed, kNotEvaluated };
const char* to_string(Verdict v);  // "confirmed", "partly confirmed", "not confirmed", "not evaluated"

struct CriterionResult {
  std::string text;
  bool evaluated = false, holds = false;                // on our runs (not evaluated: a variant is missing)
  bool thesis_evaluated = false, thesis_holds = false;  // on the thesis's figures
  std::string evidence, thesis_evidence;
  std::string why_not;  // when it does not hold on our runs: where and why, from the measurements
};

struct ConclusionResult {
  std::string id;     // "7.1.2", "8.1", ...
  std::string title;  // "Prediction horizon"
  std::string claim;  // the thesis's conclusion, in brief
  std::vector<CriterionResult> criteria;
  Verdict verdict = Verdict::kNotEvaluated;  // all evaluated criteria hold / some / none / none evaluated
  int met = 0, evaluated = 0;
};

std::vector<ConclusionResult> evaluate_thesis_conclusions(const ThesisReproduction& rep);

struct ReportContext {
  std::string command;  // shown at the top of the markdown as the command that produced it
  std::string machine;  // CPU description for the timing caveat; empty: unknown
  // Image links per plotted run, relative to the markdown file.
  std::map<const ThesisRun*, std::vector<std::string>> plots;
  // Placed before "Assumptions": the sensitivity study (thesis_sensitivity_markdown), or empty.
  std::string sensitivity_section;
};

// docs/thesis-reproduction.md: the tables with the thesis's figures beside ours, the plots, the
// verdict on each thesis conclusion, the supplementary runs and the assumptions. No timestamps:
// rerunning on the same machine changes only the timing figures.
std::string thesis_reproduction_markdown(const ThesisReproduction& rep,
                                         const std::vector<ConclusionResult>& conclusions,
                                         const ReportContext& context);

// The same tables and verdicts as fixed-width text (the terminal output of `mpcsim --thesis`).
std::string thesis_reproduction_text(const ThesisReproduction& rep, const std::vector<ConclusionResult>& conclusions);

// "20 of 30 thesis configurations completed the corner (thesis: 27 of 30); with Table 7.3.1
// retuned per speed: 25 of 30 ...; conclusions: ...".
std::string thesis_summary_line(const ThesisReproduction& rep, const std::vector<ConclusionResult>& conclusions);

}  // namespace mpcgen::sim
