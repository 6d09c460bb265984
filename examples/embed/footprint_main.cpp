// The smallest firmware around one emitted solver, for the footprint report: static Input,
// Workspace, Solution and Info (so RAM is .data + .bss), one solve() per "control period".
// Build with -DEMBED_SOLVER=<name> and link with startup.cpp and mps2.ld.
#define EMBED_STR2(x) #x
#define EMBED_STR(x) EMBED_STR2(x)
#include EMBED_STR(EMBED_SOLVER.h)

namespace solver = EMBED_SOLVER;

namespace {
solver::Input g_input;          // written by the sensor / reference code
solver::Workspace g_workspace;  // all solver memory, kept between calls for warm starts
solver::Solution g_solution;
solver::Info g_info;
}  // namespace

int main() {
  const solver::Settings settings = solver::default_settings();
  solver::reset(g_workspace);
  const solver::Status status = solver::solve(g_input, settings, g_workspace, g_solution, g_info);
  // The caller would apply g_solution.u[0] here.
  return static_cast<int>(status) <= 1 ? 0 : 1;
}
