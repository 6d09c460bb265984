// Random but physically plausible solver inputs for any generated vehicle solver: a circular
// arc reference with random curvature and speed, a perturbed initial state and previous input.
// The perturbations are sized so that input bounds, input rates and the tube become active
// in a good share of the instances.
#pragma once

#include <cmath>
#include <cstring>
#include <random>
#include <string>

namespace scenario {

template <class T>
int state_index(const char* name) {
  for (int i = 0; i < T::kNumStates; ++i) {
    if (std::strcmp(T::state_name(i), name) == 0) return i;
  }
  return -1;
}

template <class T>
int input_index(const char* name) {
  for (int i = 0; i < T::kNumInputs; ++i) {
    if (std::strcmp(T::input_name(i), name) == 0) return i;
  }
  return -1;
}

struct Knobs {
  double max_curvature = 0.25;    // 1/m
  double max_lateral_offset = 2;  // m; > tube half-width activates the tube
  double max_heading_offset = 0.3;
  double max_previous_input_offset = 0.3;  // rad; > rate limit per step activates rates
};

constexpr double kWheelbase = 2.807;  // the thesis descriptions' L = lf + lr

template <class T>
struct Builder {
  typename T::Input input{};
  double speed = 0, curvature = 0;

  void build(std::mt19937& rng, const Knobs& k = {}) {
    T::default_data(input);  // the description's run-time weights and limits, if any
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    speed = 7.0 + 4.0 * unit(rng);
    curvature = k.max_curvature * unit(rng);
    const double ts = static_cast<double>(T::kSamplingTime);
    const double heading0 = M_PI * unit(rng);
    const double x0 = 5 * unit(rng), y0 = 5 * unit(rng);
    const double delta_ref = std::atan(kWheelbase * curvature);
    double t = 0;  // start time of stage i (stages may differ in length)
    for (int i = 0; i <= T::kHorizon; ++i) {
      if (i > 0) t += static_cast<double>(T::stage_duration(i - 1));
      const double s = speed * (T::kUniformStages ? ts * i : t);
      double x, y, heading;
      if (std::fabs(curvature) < 1e-9) {
        x = x0 + s * std::cos(heading0);
        y = y0 + s * std::sin(heading0);
        heading = heading0;
      } else {
        heading = heading0 + curvature * s;
        x = x0 + (std::sin(heading) - std::sin(heading0)) / curvature;
        y = y0 - (std::cos(heading) - std::cos(heading0)) / curvature;
      }
      set_state(input.zref[i], "X", x);
      set_state(input.zref[i], "Y", y);
      set_state(input.zref[i], "psi", heading);
      set_state(input.zref[i], "v", speed);
      set_state(input.zref[i], "vx", speed);
      set_state(input.zref[i], "vy", 0.0);
      set_state(input.zref[i], "r", speed * curvature);
      if (i < T::kHorizon) {
        set_input(input.uref[i], "delta", delta_ref);
        set_input(input.uref[i], "a", 0.0);
        for (int p = 0; p < T::kParameterSlots; ++p) input.param[i][p] = 0;
      }
    }
    for (int s = 0; s < T::kNumStates; ++s) input.x0[s] = input.zref[0][s];
    const double offset = k.max_lateral_offset * unit(rng);
    add_state(input.x0, "X", -offset * std::sin(heading0));
    add_state(input.x0, "Y", offset * std::cos(heading0));
    add_state(input.x0, "psi", k.max_heading_offset * unit(rng));
    add_state(input.x0, "v", 0.5 * unit(rng));
    add_state(input.x0, "vx", 0.5 * unit(rng));
    add_state(input.x0, "vy", 0.2 * unit(rng));
    add_state(input.x0, "r", 0.1 * unit(rng));
    for (int q = 0; q < T::kNumInputs; ++q) {
      input.u_prev[q] = input.uref[0][q] + k.max_previous_input_offset * unit(rng);
    }
    if constexpr (T::kLinearModel) {
      // A linear model's matrices come with the input: a perturbed discrete integrator chain.
      for (int i = 0; i < T::kHorizon; ++i) {
        for (int r = 0; r < T::kNumStates; ++r) {
          for (int c = 0; c < T::kNumStates; ++c) input.A[i][r][c] = (r == c ? 1.0 : 0.0) + 0.05 * unit(rng);
          for (int c = 0; c < T::kNumInputs; ++c) input.B[i][r][c] = 0.1 * unit(rng);
          input.c[i][r] = 0.01 * unit(rng);
        }
        for (int r = 0; r + T::kNumInputs < T::kNumStates && r < T::kNumInputs; ++r) {
          input.A[i][r][r + T::kNumInputs] += static_cast<double>(T::kSamplingTime);
        }
      }
    }
  }

  void set_state(typename T::Scalar* z, const char* name, double value) {
    const int i = state_index<T>(name);
    if (i >= 0) z[i] = static_cast<typename T::Scalar>(value);
  }
  void add_state(typename T::Scalar* z, const char* name, double value) {
    const int i = state_index<T>(name);
    if (i >= 0) z[i] += static_cast<typename T::Scalar>(value);
  }
  void set_input(typename T::Scalar* u, const char* name, double value) {
    const int i = input_index<T>(name);
    if (i >= 0) u[i] = static_cast<typename T::Scalar>(value);
  }
};

}  // namespace scenario
