// Horizons of unequal stages (horizon.stage_durations, examples/robust/): every stage's model and
// Jacobians against the hand-written thesis model stepped by that stage's own duration, and the
// emitted durations against the description.
#include <gtest/gtest.h>

#include <random>

#include "scenario.h"
#include "solver_access.h"
#include "thesis_models.h"
#include "variants.h"

namespace {

template <class T>
class StageDurationTest : public ::testing::Test {};
TYPED_TEST_SUITE(StageDurationTest, RobustVariants, VariantName);

TYPED_TEST(StageDurationTest, DurationsAreTheDescriptions) {
  using T = TypeParam;
  // examples/robust/*.yaml: 5 stages of 10 ms, then 20 of 50 ms.
  ASSERT_EQ(T::kHorizon, 25);
  EXPECT_FALSE(T::kUniformStages);
  double horizon_time = 0;
  for (int i = 0; i < T::kHorizon; ++i) {
    EXPECT_DOUBLE_EQ(T::stage_duration(i), i < 5 ? 0.01 : 0.05) << "stage " << i;
    horizon_time += T::stage_duration(i);
  }
  EXPECT_NEAR(horizon_time, 1.05, 1e-12);
  const nlohmann::json ir = solver_access::manifest(T::kName);
  ASSERT_EQ(ir["model"]["stage_durations"].size(), 25u);
}

TYPED_TEST(StageDurationTest, EachStageIsTheThesisModelSteppedByItsDuration) {
  using T = TypeParam;
  const bool dynamic = T::kNumStates == 6;
  const bool acceleration_is_input = T::kNumInputs == 2;
  std::mt19937 rng(5);
  static typename T::Workspace ws{};
  for (int trial = 0; trial < 10; ++trial) {
    scenario::Builder<T> b;
    b.build(rng);
    auto& in = b.input;
    for (int i = 0; i < T::kHorizon; ++i)
      for (int k = 0; k < T::kNumParameters; ++k) in.param[i][k] = 0.5 * std::cos(i + trial);
    ASSERT_EQ(T::linearize(in, ws), T::Status::kOptimal);
    for (int i = 0; i < T::kHorizon; ++i) {
      const double dt = T::stage_duration(i);
      auto step = [&](std::vector<double> z, const std::vector<double>& u) {
        const double delta = u[0];
        const double a = acceleration_is_input ? u[1] : static_cast<double>(in.param[i][0]);
        const auto f = dynamic ? thesis_models::dynamic_rhs(z, delta, a) : thesis_models::kinematic_rhs(z, delta, a);
        return thesis_models::euler(z, f, dt);
      };
      typename T::Scalar A[T::kNumStates][T::kNumStates], B[T::kNumStates][T::kNumInputs], c[T::kNumStates];
      T::stage_matrices(ws, i, A, B, c);
      const std::vector<double> z(in.zref[i], in.zref[i] + T::kNumStates);
      const std::vector<double> u(in.uref[i], in.uref[i] + T::kNumInputs);
      const std::vector<double> g = step(z, u);
      for (int s = 0; s < T::kNumStates; ++s) {
        const double expected = g[static_cast<std::size_t>(s)] - in.zref[i + 1][s];
        EXPECT_NEAR(c[s], expected, 1e-12 * (1 + std::fabs(g[static_cast<std::size_t>(s)]))) << "stage " << i;
      }
      // Central differences of the hand-written model: A_i and B_i with this stage's step.
      auto check = [&](std::vector<double> zp, std::vector<double> up, std::vector<double> zm,
                       std::vector<double> um, double h, auto&& entry, const std::string& what) {
        const std::vector<double> gp = step(zp, up), gm = step(zm, um);
        for (int s = 0; s < T::kNumStates; ++s) {
          const double fd = (gp[static_cast<std::size_t>(s)] - gm[static_cast<std::size_t>(s)]) / (2 * h);
          EXPECT_NEAR(entry(s), fd, 1e-7 * (1 + std::fabs(fd))) << what << " row " << s << " stage " << i;
        }
      };
      for (int k = 0; k < T::kNumStates; ++k) {
        const double h = 1e-6 * (1 + std::fabs(z[static_cast<std::size_t>(k)]));
        auto zp = z, zm = z;
        zp[static_cast<std::size_t>(k)] += h;
        zm[static_cast<std::size_t>(k)] -= h;
        check(zp, u, zm, u, h, [&](int s) { return static_cast<double>(A[s][k]); }, "dg/dz" + std::to_string(k));
      }
      for (int k = 0; k < T::kNumInputs; ++k) {
        const double h = 1e-6;
        auto up = u, um = u;
        up[static_cast<std::size_t>(k)] += h;
        um[static_cast<std::size_t>(k)] -= h;
        check(z, up, z, um, h, [&](int s) { return static_cast<double>(B[s][k]); }, "dg/du" + std::to_string(k));
      }
    }
  }
}

}  // namespace
