#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "fake_solvers.h"
#include "mpcgen/sim/thesis/thesis_report.h"

namespace mpcgen::sim {
namespace {

TEST(ThesisRuns, CoverEveryTableWithConsistentStrategies) {
  std::set<std::string> tables;
  for (const ThesisRun& r : thesis_runs()) {
    tables.insert(r.table);
    const bool coupled_variant = r.variant.find("coupled") != std::string::npos;
    EXPECT_EQ(coupled_variant, r.strategy == Strategy::kCoupled) << r.table << " " << r.label;
    EXPECT_EQ(r.strategy == Strategy::kCruise, r.cruise_speed > 0.0) << r.table << " " << r.label;
  }
  EXPECT_EQ(tables, (std::set<std::string>{"6.5.1", "7.1.2", "7.1.3", "7.1.5", "7.2.2", "7.2.4", "7.3.1", "7.4.1"}));
  EXPECT_EQ(thesis_runs().size(), 30u);
}

TEST(ThesisReport, RunsBuiltVariantsAndMarksTheRest) {
  VariantRegistry registry;
  registry.add_generated<fake::KinLat>("kin_lat_hp25");
  registry.add_generated<fake::KinCoupled>("kin_coupled_hp25");
  const ThesisReproduction rep = run_thesis_reproduction(registry, ReproductionSetup{});
  const auto& comparisons = rep.runs;
  ASSERT_EQ(comparisons.size(), thesis_runs().size());
  int built = 0;
  for (const ThesisComparison& c : comparisons) {
    EXPECT_EQ(c.built, c.run->variant == "kin_lat_hp25" || c.run->variant == "kin_coupled_hp25");
    if (c.built) {
      ++built;
      EXPECT_GT(c.result.indicators.steps, 0);
    }
  }
  EXPECT_EQ(built, 12 + 3);  // kin_lat_hp25: 6.5.1, 7.1.2, 7.1.3, 7 x 7.3.1, 2 x 7.4.1; kin_coupled_hp25: 3
  const auto conclusions = evaluate_thesis_conclusions(rep);
  ReportContext context;
  context.command = "mpcsim --thesis --markdown x.md";
  const std::string md = thesis_reproduction_markdown(rep, conclusions, context);
  EXPECT_NE(md.find("Produced by `mpcsim --thesis --markdown x.md`"), std::string::npos);
  EXPECT_NE(md.find("### Table 7.3.1"), std::string::npos);
  EXPECT_NE(md.find("| Hp = 10 | `kin_lat_hp10` | not built"), std::string::npos);
  EXPECT_NE(md.find("R = 7.0 m turning 200°"), std::string::npos);
  // Conclusions that need an unbuilt variant are not evaluated rather than judged.
  for (const ConclusionResult& c : conclusions) {
    if (c.id == "7.1.2") {
      EXPECT_EQ(c.verdict, Verdict::kNotEvaluated);
    }
  }
  EXPECT_NE(thesis_summary_line(rep, conclusions).find("of 15 thesis configurations completed the corner"),
            std::string::npos);
}

}  // namespace
}  // namespace mpcgen::sim

namespace mpcgen::sim {
namespace {

TEST(ThesisRuns, SlugsAreFileNameSafeAndUnique) {
  std::set<std::string> slugs;
  for (const ThesisRun& r : thesis_runs()) {
    const std::string slug = thesis_run_slug(r);
    EXPECT_EQ(slug.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_"), std::string::npos) << slug;
    EXPECT_TRUE(slugs.insert(slug).second) << slug;
  }
  EXPECT_TRUE(slugs.count("table_7_3_1_kinematic_10_m_s"));
}

}  // namespace
}  // namespace mpcgen::sim

namespace mpcgen::sim {
namespace {

// A reproduction whose "runs" carry the thesis's own figures (nothing is simulated), with
// `tweak` applied to each row's indicators.
ThesisReproduction with_thesis_figures_as_ours(
    const std::function<void(const ThesisRun&, Indicators&)>& tweak = nullptr) {
  ThesisReproduction rep;
  for (const ThesisRun& run : thesis_runs()) {
    ThesisComparison c;
    c.run = &run;
    c.built = true;
    Indicators& k = c.result.indicators;
    k.dz_cm = run.thesis.dz_cm;
    k.zmax_cm = run.thesis.zmax_cm;
    k.udev_deg = run.thesis.udev_deg;
    k.tsol.mean_us = k.tsol.median_us = k.tsol.p99_us = 1000.0 * run.thesis.tsol_ms;
    k.completed = true;
    k.left_road = run.thesis.fails;
    // Fig. 7.2.1: the PI trails the speed reference more than the coupled MPC.
    k.vdev = run.strategy == Strategy::kCoupled ? 0.2 : 0.5;
    if (tweak) tweak(run, k);
    rep.runs.push_back(std::move(c));
  }
  // The thesis's Table 7.3.1 is its retuned one: the same figures in the retuned column.
  for (const ThesisComparison& c : rep.runs) {
    if (c.run->table != "7.3.1") continue;
    RetunedComparison r;
    r.run = c.run;
    r.variant = c.run->variant + "_runtime";
    r.built = true;
    r.result = c.result;
    rep.retuned.push_back(std::move(r));
  }
  return rep;
}

TEST(ThesisConclusions, EveryCriterionHoldsOnTheThesisFigures) {
  const auto conclusions = evaluate_thesis_conclusions(with_thesis_figures_as_ours());
  ASSERT_EQ(conclusions.size(), 6u);
  for (const ConclusionResult& c : conclusions) {
    EXPECT_EQ(c.verdict, Verdict::kConfirmed) << c.id;
    EXPECT_EQ(c.met, static_cast<int>(c.criteria.size())) << c.id;
    for (const CriterionResult& k : c.criteria) {
      EXPECT_TRUE(k.thesis_evaluated && k.thesis_holds) << c.id << ": " << k.text << " / " << k.thesis_evidence;
      EXPECT_TRUE(k.why_not.empty());
    }
  }
}

TEST(ThesisConclusions, ContraryNumbersAreNotConfirmedAndExplained) {
  // Swap the roles of Hp = 10 and Hp = 25, and let every constant-speed run fail.
  const ThesisRun* hp10 = find_thesis_run("7.1.2", "Hp = 10");
  const ThesisRun* hp25 = find_thesis_run("7.1.2", "Hp = 25");
  ASSERT_TRUE(hp10 && hp25);
  const auto rep = with_thesis_figures_as_ours([&](const ThesisRun& run, Indicators& k) {
    if (&run == hp10) k.dz_cm = hp25->thesis.dz_cm, k.zmax_cm = hp25->thesis.zmax_cm;
    if (&run == hp25) k.dz_cm = hp10->thesis.dz_cm, k.zmax_cm = hp10->thesis.zmax_cm;
    if (run.table == "7.3.1") k.left_road = true;
  });
  const auto conclusions = evaluate_thesis_conclusions(rep);
  for (const ConclusionResult& c : conclusions) {
    if (c.id == "7.1.2") {
      EXPECT_EQ(c.verdict, Verdict::kPartlyConfirmed);
      EXPECT_FALSE(c.criteria[0].holds);
      EXPECT_FALSE(c.criteria[1].holds);
      EXPECT_NE(c.criteria[0].why_not.find("all three horizons"), std::string::npos);
    }
    if (c.id == "7.3.1") {
      EXPECT_EQ(c.verdict, Verdict::kNotConfirmed);
      EXPECT_NE(c.criteria[1].evidence.find("kinematic none, dynamic none"), std::string::npos);
      EXPECT_FALSE(c.criteria[1].why_not.empty());
    }
    if (c.id == "8.1") {  // the udev criterion needs a speed both complete
      EXPECT_FALSE(c.criteria.back().evaluated);
    }
  }
  const std::string md = thesis_reproduction_markdown(rep, conclusions, ReportContext{"mpcsim --thesis", "", {}, ""});
  EXPECT_NE(md.find("| 7.1.2 | [Prediction horizon](#conclusion-7.1.2) | **partly confirmed** (2 of 5 criteria) |"),
            std::string::npos);
  EXPECT_NE(md.find("mean \\|v - vref\\|"), std::string::npos);  // pipes in table cells are escaped
  EXPECT_EQ(md, thesis_reproduction_markdown(rep, conclusions, ReportContext{"mpcsim --thesis", "", {}, ""}));
}

TEST(ThesisRuns, FiguresAreAFewRepresentativeRuns) {
  int figures = 0;
  for (const ThesisRun& r : thesis_runs()) figures += r.figure;
  EXPECT_EQ(figures, 4);
  EXPECT_TRUE(find_thesis_run("7.1.2", "Hp = 25")->figure);
  EXPECT_EQ(thesis_figure_text(9.0), "9.0");
  EXPECT_EQ(thesis_figure_text(2.52), "2.52");
  EXPECT_EQ(thesis_figure_text(0.0), "0");
  EXPECT_EQ(thesis_table_caption("7.3.1"), "Stability test during constant cornering speed");
}

}  // namespace
}  // namespace mpcgen::sim

namespace mpcgen::sim {
namespace {

TEST(ThesisReport, RetunedTableIsCountedBesideOneTuning) {
  // One tuning: every constant-speed run fails; retuned: the thesis's own figures.
  ThesisReproduction rep = with_thesis_figures_as_ours([](const ThesisRun& run, Indicators& k) {
    if (run.table == "7.3.1") k.left_road = true;
  });
  for (RetunedComparison& r : rep.retuned) r.result.indicators.left_road = r.run->thesis.fails;
  rep.retuned_dir = "runtime/thesis/retuned";
  const RetunedCount n = count_completed_retuned(rep);
  EXPECT_EQ(n.built, 30);
  EXPECT_EQ(n.ours, 27);
  EXPECT_EQ(n.retuned, 14);
  EXPECT_EQ(n.retuned_ours, 11);
  EXPECT_EQ(count_completed(rep).ours, 16);
  EXPECT_EQ(highest_completed_speed(rep, "kinematic", true), 14);
  EXPECT_EQ(highest_completed_speed(rep, "dynamic", true), 15);
  EXPECT_EQ(highest_completed_speed(rep, "dynamic", false), 0);
  const auto conclusions = evaluate_thesis_conclusions(rep);
  const std::string line = thesis_summary_line(rep, conclusions);
  EXPECT_NE(line.find("16 of 30 thesis configurations completed the corner (thesis: 27 of 30); with Table 7.3.1 "
                      "retuned per speed: 27 of 30 (7.3.1: 11 of 14, thesis 11; kinematic up to 14 m/s, dynamic up "
                      "to 15 m/s"),
            std::string::npos)
      << line;
  const std::string md = thesis_reproduction_markdown(rep, conclusions, ReportContext{"mpcsim --thesis", "", {}, ""});
  EXPECT_NE(md.find("### Table 7.3.1 retuned per speed"), std::string::npos);
  EXPECT_NE(md.find("| dynamic, 15 m/s | `dyn_lat_hp25_runtime` | `` | 22.3 (22.3) | 85.6 (85.6)"), std::string::npos);
  for (const ConclusionResult& c : conclusions)
    if (c.id == "7.3.1") {
      EXPECT_FALSE(c.criteria[0].holds);  // one tuning
      EXPECT_TRUE(c.criteria[2].holds);   // retuned
      EXPECT_TRUE(c.criteria[3].holds);
    }
}

}  // namespace
}  // namespace mpcgen::sim
