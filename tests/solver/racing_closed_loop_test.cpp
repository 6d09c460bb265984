// The racing example (examples/racing/racing_ltv.yaml) in closed loop: a kinematic bicycle in
// curvilinear coordinates on a track with curves in both directions and a varying width. Every
// period the test linearises the model along the previous plan shifted by one stage (A_t, B_t,
// c_t per stage) and recomputes the track boundaries as half-planes at each stage's
// linearisation point, like the CVXGEN racing controllers it stands for.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "racing_ltv.h"

namespace {

using T = racing_ltv::Traits;
constexpr int nx = T::kNumStates, nu = T::kNumInputs, hp = T::kHorizon;
using State = std::array<double, nx>;
using Control = std::array<double, nu>;
namespace st = racing_ltv::state;
namespace row = racing_ltv::general_row;

constexpr double kWheelbase = 2.5;       // m
constexpr double kCarHalfWidth = 0.9;    // m: the edges the front axle must keep clear of
constexpr double kReferenceSpeed = 13;   // m/s
constexpr double kLateralLimit = 7;      // m/s^2, as in the description
constexpr double kPi = 3.14159265358979323846;

double curvature(double s) { return 0.045 * std::sin(2 * kPi * s / 140) + 0.02 * std::sin(2 * kPi * s / 50); }
double half_width(double s) { return 2.2 + 0.5 * std::cos(2 * kPi * s / 70); }
double half_width_slope(double s) { return -0.5 * 2 * kPi / 70 * std::sin(2 * kPi * s / 70); }
double edge(double s) { return half_width(s) - kCarHalfWidth; }

// dz/dt of the kinematic bicycle (rear-axle reference) in track coordinates.
State derivative(const State& z, const Control& u) {
  const double s_dot = z[st::v] * std::cos(z[st::mu]) / (1 - z[st::n] * curvature(z[st::s]));
  return {s_dot, z[st::v] * std::sin(z[st::mu]), z[st::v] * std::tan(z[st::delta]) / kWheelbase - curvature(z[st::s]) * s_dot,
          z[st::a], u[0], u[1]};
}

// The controller's discrete model (Euler) and the plant (RK4, 5 sub-steps).
State euler(const State& z, const Control& u, double dt) {
  const State f = derivative(z, u);
  State next;
  for (int k = 0; k < nx; ++k) next[k] = z[k] + dt * f[k];
  return next;
}
State plant_step(State z, const Control& u, double dt) {
  const double h = dt / 5;
  for (int step = 0; step < 5; ++step) {
    const State k1 = derivative(z, u);
    State y;
    for (int k = 0; k < nx; ++k) y[k] = z[k] + h / 2 * k1[k];
    const State k2 = derivative(y, u);
    for (int k = 0; k < nx; ++k) y[k] = z[k] + h / 2 * k2[k];
    const State k3 = derivative(y, u);
    for (int k = 0; k < nx; ++k) y[k] = z[k] + h * k3[k];
    const State k4 = derivative(y, u);
    for (int k = 0; k < nx; ++k) z[k] += h / 6 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
  }
  return z;
}

// z_{t+1} = A z_t + B u_t + c at (zbar, ubar), by central differences of the Euler model.
void linearise(const State& zbar, const Control& ubar, double dt, T::Input& in, int stage) {
  const State g = euler(zbar, ubar, dt);
  constexpr double h = 1e-6;
  for (int c = 0; c < nx + nu; ++c) {
    State zp = zbar, zm = zbar;
    Control up = ubar, um = ubar;
    if (c < nx) {
      zp[c] += h;
      zm[c] -= h;
    } else {
      up[c - nx] += h;
      um[c - nx] -= h;
    }
    const State gp = euler(zp, up, dt), gm = euler(zm, um, dt);
    for (int r = 0; r < nx; ++r) {
      const double d = (gp[r] - gm[r]) / (2 * h);
      if (c < nx) in.A[stage][r][c] = d;
      else in.B[stage][r][c - nx] = d;
    }
  }
  for (int r = 0; r < nx; ++r) {
    double affine = g[r];
    for (int c = 0; c < nx; ++c) affine -= in.A[stage][r][c] * zbar[c];
    for (int c = 0; c < nu; ++c) affine -= in.B[stage][r][c] * ubar[c];
    in.c[stage][r] = affine;
  }
}

// The boundaries of the front axle, n + L sin(mu), against the edges +-edge(s), linearised at
// zbar: rows over (s, n, mu) as half-planes. Row 0 is the left edge (upper), row 1 the right (lower).
struct HalfPlanes {
  double C[2][3];  // coefficients of s, n, mu
  double left_upper, right_lower;
};
HalfPlanes boundaries(const State& zbar) {
  const double s = zbar[st::s], mu = zbar[st::mu];
  const double offset = kWheelbase * (std::sin(mu) - mu * std::cos(mu));  // n_front = n + L cos(mu_bar) mu + offset
  const double slope = half_width_slope(s);
  HalfPlanes h{};
  h.C[0][0] = -slope;
  h.C[1][0] = slope;
  for (int r = 0; r < 2; ++r) {
    h.C[r][1] = 1;
    h.C[r][2] = kWheelbase * std::cos(mu);
  }
  h.left_upper = edge(s) - slope * s - offset;      // n_f <= edge(s)
  h.right_lower = -edge(s) + slope * s - offset;    // n_f >= -edge(s)
  return h;
}

// Where the track is narrow (half-width below 2 m, 1.1 m of room each side of the car) the
// second weight set holds the centre line and the heading more tightly.
bool narrow(double s) { return half_width(s) < 2.0; }
void racing_weights(T::Input& in) { T::default_data(in); }
void cautious_weights(T::Input& in) {
  T::default_data(in);
  in.data.Q[st::s] = 0.2;  // progress matters less than the line
  in.data.Q[st::n] = 20;
  in.data.Q[st::mu] = 10;
  in.data.P[st::s] = 1;
  in.data.P[st::n] = 50;
  in.data.P[st::mu] = 20;
}

struct Drive {
  int steps = 0, not_optimal = 0, boundary_near = 0, lateral_active = 0, cautious_steps = 0, narrow_steps = 0;
  double worst_margin = 1e9, largest_lateral = 0, most_iterations = 0, s_final = 0;
  double narrow_offset_sum = 0;  // sum of |n| over the steps in narrow sections
  double mean_narrow_offset() const { return narrow_steps > 0 ? narrow_offset_sum / narrow_steps : 0; }
};
constexpr double kDuration = 30;  // s, about 1.3 laps of the curvature's longer period

// The closed loop, with the racing weights everywhere or (switch_weights) the cautious set while
// the stage a second ahead lies in a narrow section.
Drive drive(bool switch_weights) {
  static T::Workspace ws{};
  static T::Input in{};
  ws = T::Workspace{};
  in = T::Input{};
  T::Solution sol{};
  T::Info info{};
  T::fill_constraint_defaults(in);
  racing_weights(in);
  const double ts = static_cast<double>(T::kSamplingTime);
  State z{0, 0.5, 0.05, 8, 0, 0};
  Control applied{0, 0};
  std::array<Control, hp> plan{};
  Drive d;
  for (double t = 0; t < kDuration; t += ts, ++d.steps) {
    // Linearisation points: the previous plan shifted by one stage, simulated from the measurement.
    std::array<State, hp + 1> zbar;
    std::array<Control, hp> ubar;
    zbar[0] = z;
    for (int i = 0; i < hp; ++i) {
      ubar[static_cast<std::size_t>(i)] = plan[static_cast<std::size_t>(std::min(i + 1, hp - 1))];
      zbar[static_cast<std::size_t>(i + 1)] = euler(zbar[static_cast<std::size_t>(i)], ubar[static_cast<std::size_t>(i)], ts);
    }
    for (int i = 0; i < hp; ++i) linearise(zbar[static_cast<std::size_t>(i)], ubar[static_cast<std::size_t>(i)], ts, in, i);
    for (int k = 0; k < nx; ++k) in.x0[k] = z[k];
    for (int q = 0; q < nu; ++q) in.u_prev[q] = applied[static_cast<std::size_t>(q)];
    for (int i = 0; i <= hp; ++i) {
      const double s_ref = z[st::s] + kReferenceSpeed * ts * i;
      const double values[nx] = {s_ref, 0, 0, kReferenceSpeed, std::atan(curvature(s_ref) * kWheelbase), 0};
      for (int k = 0; k < nx; ++k) in.zref[i][k] = values[k];
      if (i < hp) in.uref[i][0] = in.uref[i][1] = 0;
    }
    // Half-planes at every stage's linearisation point (stage 0 has none: its rows are on states only).
    for (int i = 1; i <= hp; ++i) {
      const State& zb = zbar[static_cast<std::size_t>(i)];
      const HalfPlanes h = boundaries(zb);
      const int cols[3] = {st::s, st::n, st::mu};
      auto* left = i < hp ? in.general_C[i][row::left_boundary] : in.terminal_C[racing_ltv::terminal_row::left_boundary];
      auto* right = i < hp ? in.general_C[i][row::right_boundary] : in.terminal_C[racing_ltv::terminal_row::right_boundary];
      for (int k = 0; k < 3; ++k) {
        left[cols[k]] = h.C[0][k];
        right[cols[k]] = h.C[1][k];
      }
      if (i < hp) {
        in.general_upper[i][row::left_boundary] = h.left_upper;
        in.general_lower[i][row::right_boundary] = h.right_lower;
        // v^2 tan(delta) / L ~ g + g_v (v - v_bar) + g_delta (delta - delta_bar)
        const double v = zb[st::v], d = zb[st::delta];
        const double g = v * v * std::tan(d) / kWheelbase, gv = 2 * v * std::tan(d) / kWheelbase,
                     gd = v * v / (kWheelbase * std::cos(d) * std::cos(d));
        in.general_C[i][row::lateral_acceleration][st::v] = gv;
        in.general_C[i][row::lateral_acceleration][st::delta] = gd;
        in.general_lower[i][row::lateral_acceleration] = -kLateralLimit - g + gv * v + gd * d;
        in.general_upper[i][row::lateral_acceleration] = kLateralLimit - g + gv * v + gd * d;
      } else {
        in.terminal_upper[racing_ltv::terminal_row::left_boundary] = h.left_upper;
        in.terminal_lower[racing_ltv::terminal_row::right_boundary] = h.right_lower;
      }
    }
    const bool cautious = switch_weights && narrow(z[st::s] + z[st::v] * 1.0);
    if (cautious) cautious_weights(in);
    else racing_weights(in);
    d.cautious_steps += cautious;
    const T::Status status = T::solve(in, T::default_settings(), ws, sol, info);
    d.not_optimal += status != T::Status::kOptimal;
    d.most_iterations = std::max(d.most_iterations, static_cast<double>(info.iterations));
    for (int i = 0; i < hp; ++i) plan[static_cast<std::size_t>(i)] = {sol.u[i][0], sol.u[i][1]};
    applied = plan[0];
    z = plant_step(z, applied, ts);

    const double n_front = z[st::n] + kWheelbase * std::sin(z[st::mu]);
    const double margin = edge(z[st::s]) - std::max(std::fabs(n_front), std::fabs(z[st::n]));
    d.worst_margin = std::min(d.worst_margin, margin);
    d.boundary_near += margin < 0.1;
    const double lateral = z[st::v] * z[st::v] * std::tan(z[st::delta]) / kWheelbase;
    d.largest_lateral = std::max(d.largest_lateral, std::fabs(lateral));
    d.lateral_active += std::fabs(lateral) > kLateralLimit - 0.2;
    if (narrow(z[st::s])) {
      ++d.narrow_steps;
      d.narrow_offset_sum += std::fabs(z[st::n]);
    }
  }
  d.s_final = z[st::s];
  return d;
}

// The single-set drive, shared by both tests (one closed loop less, also under the sanitizers).
const Drive& racing_drive() {
  static const Drive d = drive(false);
  return d;
}

void print(const char* label, const Drive& d) {
  std::printf("[ racing_ltv, %s ] %d steps, s = %.1f m (%.2f of the reference), worst edge margin %.3f m, within 0.1 m "
              "of an edge in %d steps, |a_lat| up to %.2f m/s^2 (near the limit in %d steps), mean |n| in narrow "
              "sections %.3f m, cautious weights in %d steps, %d not optimal, at most %.0f QP iterations\n",
              label, d.steps, d.s_final, d.s_final / (kReferenceSpeed * kDuration), d.worst_margin, d.boundary_near,
              d.largest_lateral, d.lateral_active, d.mean_narrow_offset(), d.cautious_steps, d.not_optimal,
              d.most_iterations);
}

TEST(RacingClosedLoop, StaysOnTheTrackAndProgresses) {
  const Drive& d = racing_drive();
  print("one weight set", d);
  EXPECT_EQ(d.not_optimal, 0);
  EXPECT_GE(d.worst_margin, -0.05) << "the car left the track";
  EXPECT_GE(d.s_final, 0.75 * kReferenceSpeed * kDuration) << "the car must progress";
  EXPECT_GT(d.boundary_near, 0) << "the boundaries must matter (the car uses the track's width)";
  EXPECT_LE(d.largest_lateral, kLateralLimit + 0.3);
  EXPECT_GT(d.lateral_active, 0) << "the lateral-acceleration row must bind in the curves";
}

// Run-time weights: the same loop switching to the cautious set ahead of narrow sections keeps
// the car nearer the centre line there and within 0.1 m of an edge less often, and still on the
// track and progressing (the lateral-acceleration limit keeps it off the centre line in curves).
TEST(RacingClosedLoop, SwitchingWeightSetsAtRunTimeHoldsTheLineWhereTheTrackNarrows) {
  const Drive& racing = racing_drive();
  const Drive switching = drive(true);
  print("two weight sets", switching);
  EXPECT_EQ(switching.not_optimal, 0);
  EXPECT_GE(switching.worst_margin, -0.05) << "the car left the track";
  EXPECT_GE(switching.s_final, 0.75 * kReferenceSpeed * kDuration) << "the car must progress";
  EXPECT_GT(switching.cautious_steps, switching.steps / 10);
  EXPECT_LT(switching.cautious_steps, switching.steps * 9 / 10) << "both sets must be used";
  ASSERT_GT(switching.narrow_steps, 0);
  EXPECT_LT(switching.mean_narrow_offset(), 0.9 * racing.mean_narrow_offset())
      << "the cautious weights must pull the car towards the centre line where the track narrows";
  EXPECT_LT(switching.boundary_near, 0.75 * racing.boundary_near) << "and keep it off the edges more often";
}

}  // namespace
