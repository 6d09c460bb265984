// solver.linearization: shifted and solver.sqp_iterations on the unicycle parking problem of
// examples/shifted_linearization/. The QP linearised at an arbitrary point is checked against
// Ipopt on the textbook dense formulation (tests/solver/mpc_reference.h) with A_i, B_i from
// central differences of a hand-written RK4 of the unicycle and the absolute offset
// c_i = g(zbar_i, ubar_i) - A_i zbar_i - B_i ubar_i; at the reference it must reproduce the
// reference-linearised solver; in closed loop, from a lateral offset, only the shifted one parks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include "mpc_reference.h"
#include "unicycle_park_reference.h"
#include "unicycle_park_shifted.h"
#include "unicycle_park_sqp.h"
#include "test_instances.h"

namespace {

using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;
namespace ref = mpcgen::reference;
using Shifted = unicycle_park_shifted::Traits;
using Reference = unicycle_park_reference::Traits;
using Sqp = unicycle_park_sqp::Traits;
constexpr int kHp = Shifted::kHorizon;
constexpr double kTs = 0.1;

// The unicycle of the descriptions, written again: dX = v cos psi, dY = v sin psi, dpsi = omega.
Vector3d unicycle(const Vector3d& z, const Vector2d& u) {
  return {u(0) * std::cos(z(2)), u(0) * std::sin(z(2)), u(1)};
}

// `steps` classic RK4 steps over Ts: one is the descriptions' discretisation g, ten the plant.
Vector3d rk4(const Vector3d& z, const Vector2d& u, int steps = 1) {
  const double h = kTs / steps;
  Vector3d x = z;
  for (int k = 0; k < steps; ++k) {
    const Vector3d k1 = unicycle(x, u), k2 = unicycle(x + h / 2 * k1, u), k3 = unicycle(x + h / 2 * k2, u),
                   k4 = unicycle(x + h * k3, u);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

// z_{i+1} = A z + B u + c, the first-order expansion of g at (zbar, ubar) by central differences.
void linearise_at(const Vector3d& zbar, const Vector2d& ubar, MatrixXd& A, MatrixXd& B, VectorXd& c) {
  const double h = 1e-5;
  A.resize(3, 3);
  B.resize(3, 2);
  for (int k = 0; k < 3; ++k) {
    Vector3d step = Vector3d::Zero();
    step(k) = h;
    A.col(k) = (rk4(zbar + step, ubar) - rk4(zbar - step, ubar)) / (2 * h);
  }
  for (int k = 0; k < 2; ++k) {
    Vector2d step = Vector2d::Zero();
    step(k) = h;
    B.col(k) = (rk4(zbar, ubar + step) - rk4(zbar, ubar - step)) / (2 * h);
  }
  c = rk4(zbar, ubar) - A * zbar - B * ubar;
}

// The problem the descriptions state, written again.
mpc_reference::Problem park_problem() {
  mpc_reference::Problem p;
  p.hp = p.hc = kHp;
  p.Q = Vector3d(10, 10, 1).asDiagonal();
  p.R = Vector2d(0.1, 0.1).asDiagonal();
  p.P = Vector3d(100, 100, 10).asDiagonal();
  p.u_lower = Vector2d(-1, -M_PI / 2);
  p.u_upper = Vector2d(1, M_PI / 2);
  return p;
}

// A random reference (a drifting arc), initial state and linearisation point (the reference
// perturbed by up to 1 m, 1.5 rad, 1 m/s, 1 rad/s: far enough that A_i, B_i, c_i change a lot).
struct Instance {
  mpc_reference::Data data;
  Vector3d zbar[kHp];
  Vector2d ubar[kHp];
};

template <class T>
Instance random_instance(std::mt19937& rng, typename T::Input& in) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Instance s;
  const Vector3d start(2 * unit(rng), 2 * unit(rng), M_PI * unit(rng));
  const Vector2d drive(0.5 * unit(rng), 0.5 * unit(rng));
  Vector3d z = start;
  for (int i = 0; i <= kHp; ++i) {
    s.data.zref.push_back(z + 0.05 * Vector3d(unit(rng), unit(rng), unit(rng)));
    for (int k = 0; k < 3; ++k) in.zref[i][k] = s.data.zref.back()(k);
    if (i == kHp) break;
    const Vector2d u = drive + 0.1 * Vector2d(unit(rng), unit(rng));
    s.data.uref.push_back(u);
    for (int k = 0; k < 2; ++k) in.uref[i][k] = u(k);
    z = rk4(z, u);
  }
  s.data.x0 = s.data.zref[0] + Vector3d(unit(rng), unit(rng), 0.8 * unit(rng));
  s.data.u_prev = Vector2d(unit(rng), unit(rng));
  for (int k = 0; k < 3; ++k) in.x0[k] = s.data.x0(k);
  for (int k = 0; k < 2; ++k) in.u_prev[k] = s.data.u_prev(k);
  for (int i = 0; i < kHp; ++i) {
    s.zbar[i] = s.data.zref[static_cast<std::size_t>(i)] + Vector3d(unit(rng), unit(rng), 1.5 * unit(rng));
    s.ubar[i] = s.data.uref[static_cast<std::size_t>(i)] + Vector2d(unit(rng), unit(rng));
  }
  return s;
}

void fill_linearisation(Instance& s) {
  s.data.A.clear();
  s.data.B.clear();
  s.data.c.clear();
  for (int i = 0; i < kHp; ++i) {
    MatrixXd A, B;
    VectorXd c;
    linearise_at(s.zbar[i], s.ubar[i], A, B, c);
    s.data.A.push_back(A);
    s.data.B.push_back(B);
    s.data.c.push_back(c);
  }
}

template <class T>
void set_point(const Instance& s, typename T::Workspace& ws) {
  for (int i = 0; i < kHp; ++i) {
    for (int k = 0; k < 3; ++k) ws.linearization_z[i][k] = s.zbar[i](k);
    for (int k = 0; k < 2; ++k) ws.linearization_u[i][k] = s.ubar[i](k);
  }
  ws.has_linearization_point = true;
}

TEST(ShiftedLinearization, QpAtAPointMatchesIpoptOnTheDenseFormulation) {
  const mpc_reference::Problem problem = park_problem();
  std::mt19937 rng(17);
  static Shifted::Workspace ws{};
  static Shifted::Input in{};
  Shifted::Solution sol{};
  Shifted::Info info{};
  Shifted::Settings settings = Shifted::default_settings();
  int bound_active = 0;
  double worst = 0;
  for (int trial = 0; trial < test_instances(200); ++trial) {
    Instance s = random_instance<Shifted>(rng, in);
    fill_linearisation(s);
    set_point<Shifted>(s, ws);
    settings.warm_start = trial % 2 == 1;
    ASSERT_EQ(Shifted::solve(in, settings, ws, sol, info), Shifted::Status::kOptimal) << "trial " << trial;
    EXPECT_FALSE(info.linearized_at_reference) << "trial " << trial;
    EXPECT_EQ(info.sqp_iterations, 1);

    const mpc_reference::Reference reference = mpc_reference::build(problem, s.data);
    const ref::IpoptQpResult expected = ref::solve_with_ipopt(reference.qp, 1e-10);
    ASSERT_TRUE(expected.ok) << "Ipopt failed on trial " << trial;
    for (int j = 0; j < kHp; ++j) {
      for (int q = 0; q < 2; ++q) {
        const double error = std::fabs(sol.u[j][q] - expected.x(j * 2 + q));
        worst = std::max(worst, error);
        ASSERT_LT(error, 1e-6) << "u_" << j << "[" << q << "], trial " << trial;
      }
    }
    // The predicted states are those of the linearisation at the point.
    VectorXd z = s.data.x0;
    for (int i = 0; i < kHp; ++i) {
      z = (s.data.A[static_cast<std::size_t>(i)] * z + s.data.B[static_cast<std::size_t>(i)] * expected.x.segment(2 * i, 2) +
           s.data.c[static_cast<std::size_t>(i)]).eval();
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(sol.z[i + 1][k], z(k), 1e-6) << "z_" << i + 1 << ", trial " << trial;
    }
    const double cost = mpc_reference::mpc_cost(problem, s.data, expected.x);
    EXPECT_NEAR(info.objective, cost, 1e-7 * (1 + std::fabs(cost))) << "trial " << trial;
    bound_active += (expected.x.cwiseAbs() - VectorXd(problem.u_upper.replicate(kHp, 1))).maxCoeff() > -1e-7;
  }
  EXPECT_GE(bound_active, test_instances(200) / 10);
  std::printf("[ unicycle_park_shifted ] largest input difference to Ipopt %.2e; an input bound active in %d of %d\n",
              worst, bound_active, test_instances(200));
}

// Linearised at a trajectory equal to the reference, the shifted solver is the reference one.
TEST(ShiftedLinearization, AtTheReferenceReproducesTheReferenceLinearisation) {
  std::mt19937 rng(19);
  static Shifted::Workspace ws{};
  static Reference::Workspace reference_ws{};
  static Shifted::Input in{};
  static Reference::Input reference_in{};
  Shifted::Solution sol{};
  Reference::Solution expected{};
  Shifted::Info info{};
  Reference::Info reference_info{};
  for (int trial = 0; trial < test_instances(200); ++trial) {
    Instance s = random_instance<Shifted>(rng, in);
    for (int i = 0; i < kHp; ++i) {
      s.zbar[i] = s.data.zref[static_cast<std::size_t>(i)];
      s.ubar[i] = s.data.uref[static_cast<std::size_t>(i)];
    }
    set_point<Shifted>(s, ws);
    static_assert(sizeof(in) == sizeof(reference_in), "the two solvers take the same input");
    std::memcpy(&reference_in, &in, sizeof in);
    ASSERT_EQ(Shifted::solve(in, Shifted::default_settings(), ws, sol, info), Shifted::Status::kOptimal);
    ASSERT_FALSE(info.linearized_at_reference);
    ASSERT_EQ(Reference::solve(reference_in, Reference::default_settings(), reference_ws, expected, reference_info),
              Reference::Status::kOptimal);
    for (int i = 0; i < kHp; ++i) {
      for (int q = 0; q < 2; ++q) ASSERT_NEAR(sol.u[i][q], expected.u[i][q], 1e-12) << "u_" << i << ", trial " << trial;
    }
    for (int i = 0; i <= kHp; ++i) {
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(sol.z[i][k], expected.z[i][k], 1e-12) << "z_" << i << ", trial " << trial;
    }
    EXPECT_NEAR(info.objective, reference_info.objective, 1e-12 * (1 + std::fabs(reference_info.objective)));
  }
}

// The point is the last optimal plan one stage on; the reference on the first solve, after
// reset(), after a failed solve, and when g is not finite at the point.
TEST(ShiftedLinearization, PointIsTheShiftedPlanWithFallbackToTheReference) {
  std::mt19937 rng(23);
  static Shifted::Workspace ws{};
  static Shifted::Input in{};
  Shifted::Solution sol{};
  Shifted::Info info{};
  const auto settings = Shifted::default_settings();
  random_instance<Shifted>(rng, in);
  ASSERT_EQ(Shifted::solve(in, settings, ws, sol, info), Shifted::Status::kOptimal);
  EXPECT_TRUE(info.linearized_at_reference);
  ASSERT_TRUE(ws.has_linearization_point);
  for (int i = 0; i < kHp; ++i) {
    const int next = std::min(i + 1, kHp - 1);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(ws.linearization_z[i][k], sol.z[i + 1][k]);
    for (int q = 0; q < 2; ++q) EXPECT_EQ(ws.linearization_u[i][q], sol.u[next][q]);
  }
  ASSERT_EQ(Shifted::solve(in, settings, ws, sol, info), Shifted::Status::kOptimal);
  EXPECT_FALSE(info.linearized_at_reference);

  Shifted::reset(ws);
  EXPECT_FALSE(ws.has_linearization_point);
  ASSERT_EQ(Shifted::solve(in, settings, ws, sol, info), Shifted::Status::kOptimal);
  EXPECT_TRUE(info.linearized_at_reference);

  const double x0 = in.x0[0];
  in.x0[0] = std::nan("");
  EXPECT_EQ(Shifted::solve(in, settings, ws, sol, info), Shifted::Status::kInvalidInput);
  EXPECT_FALSE(ws.has_linearization_point);
  in.x0[0] = x0;
  ASSERT_EQ(Shifted::solve(in, settings, ws, sol, info), Shifted::Status::kOptimal);
  EXPECT_TRUE(info.linearized_at_reference);

  ws.linearization_z[3][2] = std::numeric_limits<double>::infinity();  // cos(inf): g is not finite there
  ASSERT_EQ(Shifted::solve(in, settings, ws, sol, info), Shifted::Status::kOptimal);
  EXPECT_TRUE(info.linearized_at_reference);
  EXPECT_TRUE(std::isfinite(sol.u[0][0]));
}

// Full-step SQP from the reference, written again with Ipopt: QP k + 1 is linearised at the
// solution (z^k, u^k) of QP k, z^k the states its linearisation predicts (z^k_0 = x0).
TEST(ShiftedLinearization, SqpIterationsMatchIpoptRelinearisedAtEachSolution) {
  const mpc_reference::Problem problem = park_problem();
  std::mt19937 rng(29);
  static Sqp::Workspace ws{};
  static Sqp::Input in{};
  Sqp::Solution sol{};
  Sqp::Info info{};
  double worst = 0, largest_step = 0;
  for (int trial = 0; trial < test_instances(200); ++trial) {
    Instance s = random_instance<Sqp>(rng, in);
    ASSERT_EQ(Sqp::solve(in, Sqp::default_settings(), ws, sol, info), Sqp::Status::kOptimal) << "trial " << trial;
    EXPECT_TRUE(info.linearized_at_reference);
    EXPECT_EQ(info.sqp_iterations, unicycle_park_sqp::kSqpIterations);
    for (int i = 0; i < kHp; ++i) {
      s.zbar[i] = s.data.zref[static_cast<std::size_t>(i)];
      s.ubar[i] = s.data.uref[static_cast<std::size_t>(i)];
    }
    VectorXd previous;
    for (int k = 0; k < unicycle_park_sqp::kSqpIterations; ++k) {
      fill_linearisation(s);
      const ref::IpoptQpResult expected = ref::solve_with_ipopt(mpc_reference::build(problem, s.data).qp, 1e-10);
      ASSERT_TRUE(expected.ok) << "Ipopt failed on trial " << trial << ", SQP iteration " << k;
      if (k > 0) largest_step = std::max(largest_step, (expected.x - previous).cwiseAbs().maxCoeff());
      previous = expected.x;
      VectorXd z = s.data.x0;
      for (int i = 0; i < kHp; ++i) {
        s.zbar[i] = z;
        s.ubar[i] = expected.x.segment(2 * i, 2);
        z = (s.data.A[static_cast<std::size_t>(i)] * z + s.data.B[static_cast<std::size_t>(i)] * s.ubar[i] +
             s.data.c[static_cast<std::size_t>(i)]).eval();
      }
    }
    for (int j = 0; j < kHp; ++j) {
      for (int q = 0; q < 2; ++q) {
        const double error = std::fabs(sol.u[j][q] - previous(j * 2 + q));
        worst = std::max(worst, error);
        ASSERT_LT(error, 1e-6) << "u_" << j << "[" << q << "], trial " << trial;
      }
    }
  }
  EXPECT_GT(largest_step, 1e-2);  // the re-linearisations change the plan
  std::printf("[ unicycle_park_sqp ] %d SQP iterations: largest input difference to Ipopt's %.2e, largest SQP step %.2e\n",
              unicycle_park_sqp::kSqpIterations, worst, largest_step);
}

// Closed loop with the plant integrated finer than the model (ten RK4 steps per period), from
// 2 m behind and 1 m to the side of the parking spot, 20 s.
struct Drive {
  Vector3d z;
  int not_optimal = 0;
};

template <class T>
Drive park(int periods = 200) {
  static typename T::Workspace ws{};
  static typename T::Input in{};
  typename T::Solution sol{};
  typename T::Info info{};
  T::reset(ws);
  Drive d{Vector3d(-2, 1, 0)};
  for (int k = 0; k < periods; ++k) {
    for (int s = 0; s < 3; ++s) in.x0[s] = d.z(s);
    d.not_optimal += T::solve(in, T::default_settings(), ws, sol, info) != T::Status::kOptimal;
    for (int q = 0; q < 2; ++q) in.u_prev[q] = sol.u[0][q];
    d.z = rk4(d.z, Vector2d(sol.u[0][0], sol.u[0][1]), 10);
  }
  std::printf("[ %s ] after 20 s: X = %.4f m, Y = %.4f m, psi = %.4f rad, %d solves not optimal\n", T::kName, d.z(0), d.z(1),
              d.z(2), d.not_optimal);
  return d;
}

TEST(ShiftedLinearization, ReferenceLinearisationNeverSteersTowardsTheSpot) {
  const Drive d = park<Reference>();
  EXPECT_EQ(d.not_optimal, 0);
  EXPECT_LT(std::fabs(d.z(0)), 0.05);
  EXPECT_GT(std::fabs(d.z(1)), 0.99);  // dY/d(anything) = 0 at the parked reference
}

TEST(ShiftedLinearization, ShiftedLinearisationParks) {
  const Drive d = park<Shifted>();
  EXPECT_EQ(d.not_optimal, 0);
  EXPECT_LT(d.z.head<2>().cwiseAbs().maxCoeff(), 0.05);
  EXPECT_LT(std::fabs(d.z(2)), 0.05);
}

TEST(ShiftedLinearization, SqpFromTheReferenceParks) {
  const Drive d = park<Sqp>();
  EXPECT_EQ(d.not_optimal, 0);
  EXPECT_LT(d.z.head<2>().cwiseAbs().maxCoeff(), 0.05);
  EXPECT_LT(std::fabs(d.z(2)), 0.05);
}

}  // namespace
