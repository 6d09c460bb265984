// The single-precision solvers (examples/embed/*_float.yaml, `solver: precision: float`) against
// their double-precision originals on inputs recorded from the thesis corner closed loop: same
// status, and u within 1e-4 relative (corner_recording::relative_u_error).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <type_traits>

#include "corner_recording.h"
#include "dyn_coupled_hp25.h"
#include "dyn_coupled_hp25_float.h"
#include "kin_lat_hp25.h"
#include "kin_lat_hp25_float.h"

namespace {

template <class D, class F>
struct Pair {
  using Double = D;
  using Float = F;
};

template <class P>
class FloatAgreementTest : public ::testing::Test {};
using Pairs = ::testing::Types<Pair<dyn_coupled_hp25::Traits, dyn_coupled_hp25_float::Traits>,
                               Pair<kin_lat_hp25::Traits, kin_lat_hp25_float::Traits>>;
struct PairName {
  template <class P>
  static std::string GetName(int) { return P::Float::kName; }
};
TYPED_TEST_SUITE(FloatAgreementTest, Pairs, PairName);

constexpr int kCases = 80;
constexpr double kTolerance = 1e-4;

TYPED_TEST(FloatAgreementTest, ScalarIsFloatAndSettingsAreSinglePrecision) {
  using F = typename TypeParam::Float;
  static_assert(std::is_same_v<typename F::Scalar, float>);
  static_assert(sizeof(typename F::Input) * 2 == sizeof(typename TypeParam::Double::Input));
  const auto s = F::default_settings();
  EXPECT_GE(s.tolerance, 1e-6f) << "a float tolerance below ~10 eps cannot be met";
  EXPECT_LE(s.tolerance, 1e-4f);
}

// Each recorded QP solved from a cold start by both solvers.
TYPED_TEST(FloatAgreementTest, ColdSolvesAgreeOnRecordedCornerInputs) {
  using D = typename TypeParam::Double;
  using F = typename TypeParam::Float;
  const auto inputs = corner_recording::record_corner<D>(kCases);
  ASSERT_GE(inputs.size(), 20u);
  static typename D::Workspace wd{};
  static typename F::Workspace wf{};
  typename D::Solution sd{};
  typename F::Solution sf{};
  typename D::Info id{};
  typename F::Info inf{};
  double worst = 0, worst_strict = 0;
  int active = 0;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    D::reset(wd);
    F::reset(wf);
    const auto status_d = D::solve(inputs[k], D::default_settings(), wd, sd, id);
    const auto status_f = F::solve(corner_recording::convert_input<F, D>(inputs[k]), F::default_settings(), wf, sf, inf);
    EXPECT_EQ(static_cast<int>(status_d), static_cast<int>(status_f)) << "case " << k;
    EXPECT_EQ(static_cast<int>(status_d), 0) << "case " << k;
    const double err = corner_recording::relative_u_error(sf.u, sd.u);
    EXPECT_LE(err, kTolerance) << "case " << k << " (" << id.active_constraints << " active)";
    worst = std::max(worst, err);
    worst_strict = std::max(worst_strict, corner_recording::relative_u_error(sf.u, sd.u, 1e-3));
    active += id.active_constraints > 0;
  }
  std::printf("%s: %zu cold solves, %d with active constraints, worst relative u error %.3g (%.3g with a floor of 1e-3)\n",
              F::kName, inputs.size(), active, worst, worst_strict);
  ::testing::Test::RecordProperty("worst_relative_u_error", std::to_string(worst));
}

// The recorded sequence with warm starts, as a controller runs it.
TYPED_TEST(FloatAgreementTest, WarmStartedSequenceAgrees) {
  using D = typename TypeParam::Double;
  using F = typename TypeParam::Float;
  const auto inputs = corner_recording::record_corner<D>(0);
  ASSERT_GE(inputs.size(), 100u);
  static typename D::Workspace wd{};
  static typename F::Workspace wf{};
  D::reset(wd);
  F::reset(wf);
  typename D::Solution sd{};
  typename F::Solution sf{};
  typename D::Info id{};
  typename F::Info inf{};
  double worst = 0;
  int failures = 0;
  for (std::size_t k = 0; k < inputs.size(); k += 5) {
    const auto status_d = D::solve(inputs[k], D::default_settings(), wd, sd, id);
    const auto status_f = F::solve(corner_recording::convert_input<F, D>(inputs[k]), F::default_settings(), wf, sf, inf);
    const double err = corner_recording::relative_u_error(sf.u, sd.u);
    worst = std::max(worst, err);
    if (static_cast<int>(status_d) != 0 || static_cast<int>(status_f) != 0 || err > kTolerance) {
      if (++failures <= 5)
        ADD_FAILURE() << "step " << k << ": status " << static_cast<int>(status_d) << " / " << static_cast<int>(status_f)
                      << ", relative u error " << err;
    }
  }
  EXPECT_EQ(failures, 0);
  std::printf("%s: %zu warm solves, worst relative u error %.3g\n", F::kName, (inputs.size() + 4) / 5, worst);
}

}  // namespace
