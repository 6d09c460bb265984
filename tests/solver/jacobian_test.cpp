// Generated models and Jacobians: the discrete dynamics against the hand-written thesis
// models, and A_i, B_i against central finite differences of the discrete dynamics.
#include <gtest/gtest.h>

#include <random>

#include "scenario.h"
#include "thesis_models.h"
#include "variants.h"

namespace {

template <class T>
class ThesisModelTest : public ::testing::Test {};
TYPED_TEST_SUITE(ThesisModelTest, ThesisVariants, VariantName);
template <class T>
class JacobianTest : public ::testing::Test {};
TYPED_TEST_SUITE(JacobianTest, NonlinearVariants, VariantName);

template <class T>
void discrete(const std::vector<double>& z, const std::vector<double>& u, const std::vector<double>& p,
              std::vector<double>& next) {
  typename T::Scalar zs[T::kNumStates], us[T::kNumInputs], ps[T::kParameterSlots] = {}, out[T::kNumStates];
  for (int i = 0; i < T::kNumStates; ++i) zs[i] = z[static_cast<std::size_t>(i)];
  for (int i = 0; i < T::kNumInputs; ++i) us[i] = u[static_cast<std::size_t>(i)];
  for (int i = 0; i < T::kNumParameters; ++i) ps[i] = p[static_cast<std::size_t>(i)];
  T::discrete_dynamics(zs, us, ps, out);
  next.assign(out, out + T::kNumStates);
}

TYPED_TEST(ThesisModelTest, DiscreteDynamicsMatchHandWrittenThesisModel) {
  using T = TypeParam;
  const bool dynamic = T::kNumStates == 6;
  const bool acceleration_is_input = T::kNumInputs == 2;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> z(T::kNumStates);
    for (auto& zi : z) zi = 10 * unit(rng);
    z[2] = M_PI * unit(rng);
    z[3] = 8 + 4 * unit(rng);  // v or vx > 0
    if (dynamic) {
      z[4] = 0.5 * unit(rng);
      z[5] = 0.5 * unit(rng);
    }
    const double delta = 0.6 * unit(rng), a = 3 * unit(rng);
    std::vector<double> u = acceleration_is_input ? std::vector<double>{delta, a} : std::vector<double>{delta};
    std::vector<double> p = acceleration_is_input ? std::vector<double>{} : std::vector<double>{a};
    std::vector<double> generated;
    discrete<T>(z, u, p, generated);
    const auto f = dynamic ? thesis_models::dynamic_rhs(z, delta, a) : thesis_models::kinematic_rhs(z, delta, a);
    const auto expected = thesis_models::euler(z, f, static_cast<double>(T::kSamplingTime));
    for (int i = 0; i < T::kNumStates; ++i) {
      EXPECT_NEAR(generated[static_cast<std::size_t>(i)], expected[static_cast<std::size_t>(i)],
                  1e-12 * (1 + std::fabs(expected[static_cast<std::size_t>(i)])))
          << "state " << T::state_name(i);
    }
  }
}

TYPED_TEST(JacobianTest, JacobiansMatchCentralFiniteDifferences) {
  using T = TypeParam;
  std::mt19937 rng(11);
  static typename T::Workspace ws{};
  for (int trial = 0; trial < 20; ++trial) {
    scenario::Builder<T> b;
    b.build(rng);
    auto& in = b.input;
    for (int i = 0; i < T::kHorizon; ++i) {
      for (int q = 0; q < T::kNumInputs; ++q) in.uref[i][q] += 0.05 * std::sin(i + q + trial);
      for (int k = 0; k < T::kNumParameters; ++k) in.param[i][k] = 0.5 * std::cos(i + trial);
    }
    ASSERT_EQ(T::linearize(in, ws), T::Status::kOptimal);
    for (int i = 0; i < T::kHorizon; i += 3) {
      typename T::Scalar A[T::kNumStates][T::kNumStates], B[T::kNumStates][T::kNumInputs], c[T::kNumStates];
      T::stage_matrices(ws, i, A, B, c);
      const std::vector<double> z(in.zref[i], in.zref[i] + T::kNumStates);
      const std::vector<double> u(in.uref[i], in.uref[i] + T::kNumInputs);
      const std::vector<double> p(in.param[i], in.param[i] + T::kParameterSlots);
      std::vector<double> g;
      discrete<T>(z, u, p, g);
      for (int s = 0; s < T::kNumStates; ++s) {
        EXPECT_NEAR(c[s], g[static_cast<std::size_t>(s)] - in.zref[i + 1][s], 1e-12 * (1 + std::fabs(g[static_cast<std::size_t>(s)])));
      }
      auto check_column = [&](std::vector<double> zp, std::vector<double> up, std::vector<double> zm,
                              std::vector<double> um, double h, auto&& entry, const std::string& what) {
        std::vector<double> gp, gm;
        discrete<T>(zp, up, p, gp);
        discrete<T>(zm, um, p, gm);
        for (int s = 0; s < T::kNumStates; ++s) {
          const double fd = (gp[static_cast<std::size_t>(s)] - gm[static_cast<std::size_t>(s)]) / (2 * h);
          EXPECT_NEAR(entry(s), fd, 1e-7 * (1 + std::fabs(fd))) << what << " row " << T::state_name(s) << " stage " << i;
        }
      };
      for (int k = 0; k < T::kNumStates; ++k) {
        const double h = 1e-6 * (1 + std::fabs(z[static_cast<std::size_t>(k)]));
        auto zp = z, zm = z;
        zp[static_cast<std::size_t>(k)] += h;
        zm[static_cast<std::size_t>(k)] -= h;
        check_column(zp, u, zm, u, h, [&](int s) { return static_cast<double>(A[s][k]); }, std::string("dg/d") + T::state_name(k));
      }
      for (int k = 0; k < T::kNumInputs; ++k) {
        const double h = 1e-6;
        auto up = u, um = u;
        up[static_cast<std::size_t>(k)] += h;
        um[static_cast<std::size_t>(k)] -= h;
        check_column(z, up, z, um, h, [&](int s) { return static_cast<double>(B[s][k]); }, std::string("dg/d") + T::input_name(k));
      }
    }
  }
}

}  // namespace
