// Records closed-loop sequences of solves with the C++ API, inputs and outputs, as JSON (doubles
// written to round trip exactly). The Python tests feed the same inputs, in the same order, to one
// Solver of each module and must get the same outputs: that checks the copying of every field,
// the settings and that the workspace (the warm start) is kept between calls.
// Usage: record_solves <output.json>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>

#include "double_integrator.h"
#include "kin_lat_hp25.h"

namespace {

using nlohmann::json;

template <class T, std::size_t N>
json flat(const T (&values)[N]) {
  json out = json::array();
  for (const T& v : values) out.push_back(v);
  return out;
}
template <class T, std::size_t M, std::size_t N>
json flat(const T (&values)[M][N]) {
  json out = json::array();
  for (const auto& row : values) out.push_back(flat(row));
  return out;
}
template <class T, std::size_t L, std::size_t M, std::size_t N>
json flat(const T (&values)[L][M][N]) {
  json out = json::array();
  for (const auto& block : values) out.push_back(flat(block));
  return out;
}

template <class Traits>
json outputs(typename Traits::Status status, const typename Traits::Solution& sol, const typename Traits::Info& info) {
  return {{"status", static_cast<int>(status)},
          {"u", flat(sol.u)},
          {"z", flat(sol.z)},
          {"slack", flat(sol.slack)},
          {"iterations", info.iterations},
          {"active_constraints", info.active_constraints},
          {"objective", info.objective},
          {"primal_residual", info.primal_residual},
          {"dual_residual", info.dual_residual}};
}

// The double integrator follows a circle of radius 1 m from 1.5 m outside it under a constant
// push: input bounds, rates and the soft tube are active in the first steps.
json record_double_integrator() {
  using namespace double_integrator;
  static Workspace workspace{};
  static Input in{};
  static Solution sol{};
  Info info{};
  const Settings settings = default_settings();
  const double ts = kSamplingTime;
  double z[kNumStates] = {1.5, 0.0, 0.0, 0.0};
  json steps = json::array();
  for (int step = 0; step < 40; ++step) {
    for (int i = 0; i < kHorizon; ++i) {
      for (int r = 0; r < kNumStates; ++r)
        for (int k = 0; k < kNumStates; ++k) in.A[i][r][k] = r == k ? 1.0 : 0.0;
      in.A[i][state::x][state::vx] = in.A[i][state::y][state::vy] = ts;
      in.B[i][state::x][input::ax] = in.B[i][state::y][input::ay] = 0.5 * ts * ts;
      in.B[i][state::vx][input::ax] = in.B[i][state::vy][input::ay] = ts;
      in.c[i][state::vx] = 0.02 * ts;  // the push the model knows about
    }
    for (int i = 0; i <= kHorizon; ++i) {
      const double angle = 0.5 * ts * (step + i);
      in.zref[i][state::x] = std::cos(angle);
      in.zref[i][state::y] = std::sin(angle);
      in.zref[i][state::vx] = -0.5 * std::sin(angle);
      in.zref[i][state::vy] = 0.5 * std::cos(angle);
      if (i < kHorizon) {
        in.uref[i][input::ax] = -0.25 * std::cos(angle);
        in.uref[i][input::ay] = -0.25 * std::sin(angle);
      }
    }
    for (int s = 0; s < kNumStates; ++s) in.x0[s] = z[s];
    json input = {{"x0", flat(in.x0)}, {"zref", flat(in.zref)}, {"uref", flat(in.uref)},
                  {"u_prev", flat(in.u_prev)}, {"A", flat(in.A)}, {"B", flat(in.B)}, {"c", flat(in.c)}};
    const Status status = solve(in, settings, workspace, sol, info);
    steps.push_back({{"input", input}, {"output", outputs<Traits>(status, sol, info)}});
    const double* u = sol.u[0];
    const double next[kNumStates] = {z[0] + ts * z[2] + 0.5 * ts * ts * u[0], z[1] + ts * z[3] + 0.5 * ts * ts * u[1],
                                     z[2] + ts * (u[0] + 0.03), z[3] + ts * u[1]};  // the push is 0.03, not 0.02
    for (int s = 0; s < kNumStates; ++s) z[s] = next[s];
    for (int q = 0; q < kNumInputs; ++q) in.u_prev[q] = u[q];
  }
  return steps;
}

// The kinematic lateral controller at 10 m/s, starting 0.5 m and 0.05 rad off a straight path,
// with a changing acceleration parameter.
json record_kin_lat_hp25() {
  using namespace kin_lat_hp25;
  static Workspace workspace{};
  static Input in{};
  static Solution sol{};
  Info info{};
  const Settings settings = default_settings();
  const double ts = kSamplingTime;
  double z[kNumStates] = {0.0, 0.5, 0.05, 10.0};
  json steps = json::array();
  for (int step = 0; step < 40; ++step) {
    for (int i = 0; i <= kHorizon; ++i) {
      in.zref[i][state::X] = z[state::X] + 10.0 * ts * i;
      in.zref[i][state::Y] = 0.0;
      in.zref[i][state::psi] = 0.0;
      in.zref[i][state::v] = 10.0;
    }
    for (int i = 0; i < kHorizon; ++i) in.param[i][0] = 0.1 * std::sin(0.3 * (step + i));
    for (int s = 0; s < kNumStates; ++s) in.x0[s] = z[s];
    json input = {{"x0", flat(in.x0)}, {"zref", flat(in.zref)}, {"uref", flat(in.uref)},
                  {"u_prev", flat(in.u_prev)}, {"param", flat(in.param)}};
    const Status status = solve(in, settings, workspace, sol, info);
    steps.push_back({{"input", input}, {"output", outputs<Traits>(status, sol, info)}});
    double next[kNumStates];
    discrete_dynamics(z, sol.u[0], in.param[0], next);
    for (int s = 0; s < kNumStates; ++s) z[s] = next[s];
    for (int q = 0; q < kNumInputs; ++q) in.u_prev[q] = sol.u[0][q];
  }
  return steps;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: record_solves <output.json>\n";
    return 2;
  }
  const json recording = {{"double_integrator", record_double_integrator()}, {"kin_lat_hp25", record_kin_lat_hp25()}};
  std::ofstream out(argv[1]);
  out << recording.dump();
  out.close();
  if (!out) {
    std::cerr << "record_solves: cannot write " << argv[1] << "\n";
    return 1;
  }
  return 0;
}
