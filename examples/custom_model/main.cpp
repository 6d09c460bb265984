// A user's own controller: the unicycle solver generated at build time by
// mpcgen_add_solver() (see CMakeLists.txt), closing the loop on its own model.
// The robot starts 0.5 m beside a straight path at 1 m/s and must settle onto it.
#include <cmath>
#include <cstdio>

#include "unicycle.h"

int main() {
  using namespace unicycle;
  static Workspace workspace{};  // static storage: no heap, keeps the warm start
  Input in{};
  Solution sol{};
  Info info{};
  const Settings settings = default_settings();
  double z[kNumStates] = {0.0, 0.5, 0.0, 1.0};  // X, Y, psi, v
  double u_prev[kNumInputs] = {0.0, 0.0};
  for (int step = 0; step < 100; ++step) {
    for (int i = 0; i <= kHorizon; ++i) {  // the path y = 0 travelled at 1 m/s
      in.zref[i][state::X] = z[state::X] + 1.0 * kSamplingTime * i;
      in.zref[i][state::Y] = 0.0;
      in.zref[i][state::psi] = 0.0;
      in.zref[i][state::v] = 1.0;
    }
    for (int s = 0; s < kNumStates; ++s) in.x0[s] = z[s];
    for (int q = 0; q < kNumInputs; ++q) in.u_prev[q] = u_prev[q];
    const Status status = solve(in, settings, workspace, sol, info);
    if (status != Status::kOptimal) {
      std::printf("step %d: %s\n", step, to_string(status));
      return 1;
    }
    for (int q = 0; q < kNumInputs; ++q) u_prev[q] = sol.u[0][q];
    double next[kNumStates];
    discrete_dynamics(z, sol.u[0], in.param[0], next);  // the plant is the model itself here
    for (int s = 0; s < kNumStates; ++s) z[s] = next[s];
    if (step % 20 == 0) {
      std::printf("t = %4.2f s  y = %+.4f m  psi = %+.4f rad  u = (%+.3f, %+.3f)  %d iterations\n",
                  step * kSamplingTime, z[state::Y], z[state::psi], sol.u[0][0], sol.u[0][1], info.iterations);
    }
  }
  const bool settled = std::fabs(z[state::Y]) < 0.01 && std::fabs(z[state::psi]) < 0.01;
  std::printf("after 5 s: y = %+.5f m, psi = %+.5f rad: %s\n", z[state::Y], z[state::psi], settled ? "settled" : "NOT settled");
  return settled ? 0 : 1;
}
