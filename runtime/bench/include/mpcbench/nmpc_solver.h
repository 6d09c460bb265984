// NMPC reference (issue 4, item 2): the full nonlinear MPC problem of a generated variant, solved
// by Ipopt in multiple-shooting form. Same cost, bounds, rates and soft tube as the LTV solver
// (weights and layout read from generated/<name>/<name>.json), but with the nonlinear discrete
// model g = Traits::discrete_dynamics as equality constraints instead of its linearisation at the
// references:
//
//   variables  w = [u_0, z_1, u_1, z_2, ..., u_{Hp-1}, z_Hp, s_0 .. s_{ns-1}]   (Hc = Hp)
//   minimise   sum_{i=1}^{Hp-1} dz_i'Q dz_i + dz_Hp'P dz_Hp + sum_{i=0}^{Hp-1} du_i'R du_i
//              + sum_k (rho_k s_k + q_k s_k^2),     dz_i = z_i - zref_i, du_i = u_i - uref_i
//   subject to z_{i+1} = g(z_i, u_i, p_i), z_0 = x0            (Hp * nx equalities)
//              u_lower <= u_i <= u_upper
//              rate rows: lower <= u_j[q] - u_{j-1}[q] <= upper, u_{-1} = u_prev (j = 0..Hp-1)
//              state rows (i = 1..Hp): tube  lower <= z_i[x] - zref_i[x] <= upper,
//                                      bound lower <= z_i[x] <= upper
//              a row of soft set k is relaxed by s_k >= 0 on both sides (as the emitted solver does)
//
// Derivatives: the constraint Jacobian is dense per stage block (block-banded overall); dg/dz and
// dg/du come from central finite differences of discrete_dynamics (the generated code only
// evaluates its Jacobians at the references). The Hessian of the Lagrangian is Ipopt's
// limited-memory (L-BFGS) approximation (or, optionally, the cost's exact Hessian: Gauss-Newton). Warm start: the previous solution shifted by one stage.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mpcbench {

struct NmpcRow {
  enum Kind { kRate, kTube, kBound } kind = kRate;
  int index = 0;  // input (rate) or state (tube, bound)
  double lower = 0.0, upper = 0.0;
  int slack = -1;  // soft set, -1: hard
};

struct NmpcProblem {
  std::string name;
  int nx = 0, nu = 0, np = 0, horizon = 0;
  // g(z, u, p) -> z_next; p has max(np, 1) entries.
  std::function<void(const double* z, const double* u, const double* p, double* z_next)> dynamics;
  std::vector<double> Q, R, P;            // row-major nx*nx, nu*nu, nx*nx
  std::vector<double> u_lower, u_upper;   // nu
  std::vector<NmpcRow> input_rows, state_rows;
  std::vector<double> slack_linear, slack_quadratic;  // rho_k, q_k per soft set
};

// Fills everything but `dynamics` and `horizon` from generated/<name>/<name>.json (Q, R, P,
// input box, input rows, state rows, slacks). Throws std::runtime_error if it cannot.
NmpcProblem load_nmpc_problem(const std::string& variant);

struct NmpcData {
  std::vector<double> x0;      // nx
  std::vector<double> zref;    // (Hp + 1) * nx
  std::vector<double> uref;    // Hp * nu
  std::vector<double> param;   // Hp * max(np, 1)
  std::vector<double> u_prev;  // nu
};

struct NmpcSettings {
  double tol = 1e-8;            // Ipopt tol (constr_viol_tol 1e-8 too)
  int max_iter = 200;
  bool warm_start = true;       // initial point: the previous solution shifted by one stage
  double max_cpu_time = 1e6;    // [s] per solve
  int print_level = 0;
  // false (default): Ipopt's limited-memory (L-BFGS) Hessian of the Lagrangian. true: the exact
  // cost Hessian only (Gauss-Newton: the constraints' curvature is dropped); it converges to the
  // same KKT point, with one linear solve per iteration instead of L-BFGS's low-rank ones.
  bool gauss_newton = false;
};

struct NmpcResult {
  std::vector<double> u;      // Hp * nu
  std::vector<double> z;      // (Hp + 1) * nx, z_0 = x0
  std::vector<double> slack;  // per soft set
  double objective = 0.0;     // the MPC cost above
  int ipopt_status = 0;       // Ipopt::ApplicationReturnStatus
  int iterations = 0;
  bool ok = false;            // Solve_Succeeded or Solved_To_Acceptable_Level
};

class NmpcSolver {
 public:
  explicit NmpcSolver(NmpcProblem problem, NmpcSettings settings = {});
  ~NmpcSolver();
  NmpcSolver(const NmpcSolver&) = delete;
  NmpcSolver& operator=(const NmpcSolver&) = delete;

  const NmpcResult& solve(const NmpcData& data);
  void reset();  // forget the warm start
  const NmpcProblem& problem() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mpcbench
