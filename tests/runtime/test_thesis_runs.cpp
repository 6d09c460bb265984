#include <gtest/gtest.h>

#include <set>

#include "fake_solvers.h"
#include "mpcgen/sim/thesis_report.h"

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
  const auto comparisons =
      run_thesis_reproduction(registry, make_thesis_corner(), VehicleParams{}, nullptr);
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
  const std::string md = thesis_comparison_markdown(comparisons, VehicleParams{}, CornerGeometry{});
  EXPECT_NE(md.find("### Table 7.3.1"), std::string::npos);
  EXPECT_NE(md.find("| Hp = 10 | `kin_lat_hp10` | not built"), std::string::npos);
  EXPECT_NE(md.find("R = 7.0 m over 200 deg"), std::string::npos);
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
