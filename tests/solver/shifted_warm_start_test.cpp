// The map of the shifted warm start (layout::shifted_groups, Settings::shift_warm_start): each QP
// row and variable to the same row or variable one stage earlier. Checked against the layouts
// written out by hand for two solvers, and as a property on solvers with every kind of row
// (rate rows with a distinct first step, soft rows per row, general and terminal rows).
#include <gtest/gtest.h>

#include <vector>

#include "axis_jerk_hp40.h"
#include "dyn_coupled_hp25.h"
#include "general_rows.h"
#include "kin_lat_hp25_free.h"
#include "soft_rows_per_row.h"
#include "terminal_rows.h"

namespace {

// The axis tracker: 3 state rows per stage i = 1 … 40 (velocity, acceleration, jerk), no input
// rows, one input per stage and no slack.
TEST(ShiftedWarmStartMap, AxisTrackerByHand) {
  namespace s = axis_jerk_hp40;
  constexpr s::layout::ShiftedGroups map = s::layout::shifted_groups();
  static_assert(s::kNumConstraints == 120 && s::kNumVariables == 40);
  for (int r = 0; r < 120; ++r) EXPECT_EQ(map.group[r], r < 3 ? -1 : r - 3) << "row " << r;
  for (int k = 0; k < 40; ++k) EXPECT_EQ(map.group[120 + k], k == 0 ? -1 : 120 + k - 1) << "variable " << k;
}

// dyn_coupled_hp25: the steering-rate row of each step j = 0 … 24 (rows 0 … 24), then per stage
// i = 1 … 25 four rows (two soft tube rows, each two sides); variables: the tube's shared slack,
// then (steering, acceleration) per step.
TEST(ShiftedWarmStartMap, DynamicBicycleByHand) {
  namespace s = dyn_coupled_hp25;
  constexpr s::layout::ShiftedGroups map = s::layout::shifted_groups();
  static_assert(s::kNumConstraints == 125 && s::kNumVariables == 51);
  for (int j = 0; j < 25; ++j) EXPECT_EQ(map.group[j], j == 0 ? -1 : j - 1) << "rate row " << j;
  for (int r = 25; r < 125; ++r) EXPECT_EQ(map.group[r], r < 29 ? -1 : r - 4) << "tube row " << r;
  EXPECT_EQ(map.group[125], 125) << "the slack is its own";
  for (int v = 1; v < 51; ++v) EXPECT_EQ(map.group[125 + v], v < 3 ? -1 : 125 + v - 2) << "variable " << v;
}

struct Row {
  int begin, end;
  bool soft;
  int shifted;
};

// For any layout: a row moves to an earlier row of the same kind whose span is its own moved by
// one control step (or the same, where inputs are held after Hc, or where the span starts at the
// first column); a row is its own image only on z_Hp; no two groups share an image; and each
// input's bound moves to the same input one step earlier.
template <int kConstraints, int kVariables, int kInputs, int kSlacks, class Map>
void expect_a_stage_shift(const std::vector<Row>& rows, const Map& map) {
  ASSERT_EQ(static_cast<int>(rows.size()), kConstraints);
  std::vector<int> images(kConstraints + kVariables, 0);
  for (int r = 0; r < kConstraints; ++r) {
    const int s = map.group[r];
    if (s < 0) continue;
    ++images[s];
    ASSERT_LE(s, r) << "row " << r;
    EXPECT_EQ(rows[s].soft, rows[r].soft) << "row " << r << " -> " << s;
    if (s == r) continue;  // a terminal row
    const Row& a = rows[r];
    const Row& b = rows[s];
    EXPECT_TRUE(b.end == a.end - kInputs || b.end == a.end) << "row " << r << " [" << a.begin << ", " << a.end << ") -> " << s
                                                            << " [" << b.begin << ", " << b.end << ")";
    EXPECT_TRUE(b.begin == a.begin - kInputs || b.begin == a.begin) << "row " << r << " -> " << s;
    EXPECT_LT(b.end - b.begin, a.end - a.begin + 1) << "row " << r << " -> " << s;
  }
  for (int v = 0; v < kVariables; ++v) {
    const int image = map.group[kConstraints + v];
    if (v < kSlacks) {
      EXPECT_EQ(image, kConstraints + v);
    } else {
      EXPECT_EQ(image, v < kSlacks + kInputs ? -1 : kConstraints + v - kInputs) << "variable " << v;
    }
    if (image >= 0) ++images[image];
  }
  for (int g = 0; g < kConstraints + kVariables; ++g) EXPECT_LE(images[g], 1) << "group " << g << " is the image of two";
}

#define EXPECT_A_STAGE_SHIFT(ns)                                                                                   \
  do {                                                                                                             \
    std::vector<Row> rows;                                                                                         \
    ns::layout::for_each_row([&rows](int, ns::layout::Span span, bool soft, int shifted) {                         \
      rows.push_back({span.begin, span.end, soft, shifted});                                                       \
      if (soft) rows.push_back({span.begin, span.end, soft, shifted < 0 ? -1 : shifted + 1});                      \
    });                                                                                                            \
    for (int r = 0; r < ns::kNumConstraints; ++r) EXPECT_EQ(ns::layout::shifted_groups().group[r], rows[r].shifted); \
    expect_a_stage_shift<ns::kNumConstraints, ns::kNumVariables, ns::kNumInputs, ns::kNumSlacks>(                  \
        rows, ns::layout::shifted_groups());                                                                       \
  } while (false)

TEST(ShiftedWarmStartMap, FreeFirstStepRateRows) { EXPECT_A_STAGE_SHIFT(kin_lat_hp25_free); }
TEST(ShiftedWarmStartMap, SoftRowsPerRow) { EXPECT_A_STAGE_SHIFT(soft_rows_per_row); }
TEST(ShiftedWarmStartMap, GeneralRows) { EXPECT_A_STAGE_SHIFT(general_rows); }
TEST(ShiftedWarmStartMap, TerminalRows) {
  EXPECT_A_STAGE_SHIFT(terminal_rows);
  // Its rows on z_Hp come last and are their own images.
  const auto map = terminal_rows::layout::shifted_groups();
  EXPECT_EQ(map.group[terminal_rows::kNumConstraints - 1], terminal_rows::kNumConstraints - 1);
}
TEST(ShiftedWarmStartMap, AxisTrackerAndDynamicBicycleAsProperties) {
  EXPECT_A_STAGE_SHIFT(axis_jerk_hp40);
  EXPECT_A_STAGE_SHIFT(dyn_coupled_hp25);
}

}  // namespace
