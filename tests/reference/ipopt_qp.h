// Ipopt reference solver for dense convex QPs (test and benchmark use only).
//
//     min ½ xᵀH x + fᵀx   s.t.   lbA ≤ A x ≤ ubA,   lb ≤ x ≤ ub,     |bound| ≥ 1e20: no bound.
//
// HOW THE REFERENCE IS COMPUTED
//
//  1. Ipopt (TNLP with exact, constant Hessian H and constant Jacobian A) solves the QP with
//     tol = `tol` (default 1e-12), dual_inf_tol / constr_viol_tol / compl_inf_tol = max(tol, 1e-12)
//     as well, acceptable termination disabled (acceptable_iter 0), bound_relax_factor 0 (so
//     bounds are not relaxed by 1e-8), mu_strategy adaptive, print_level 0 and no banner
//     (sb yes). The QP is passed exactly: no approximation, no scaling of our own.
//     The adaptive μ comes from Mehrotra's probing heuristic (mu_oracle probing, the usual choice
//     for convex QPs) unless the caller asks for Ipopt's default, the quality function, as the
//     benchmarks do (they time Ipopt as users run it): on the QPs of `QpIpoptTest.*` probing took
//     57 s instead of 81 s with the same answers (the polish below decides the last digits), and
//     the quality function's golden-section search times each of its trial points with getrusage.
//  2. An interior-point solution is only accurate to about 1e-8 (it stays at distance ~√μ
//     from the active constraints in degenerate directions). Ipopt's point is therefore
//     POLISHED: the active set is read off Ipopt's solution (a side is active when its
//     multiplier magnitude exceeds its slack; lbA == ubA rows and lb == ub variables are
//     equalities), and the equality-constrained KKT system
//              [ H  Cᵀ ] [x]   [ −f  ]
//              [ C  0  ] [y] = [ b_C ]
//     is solved with Eigen's dense full-pivoting LU. The polished point is accepted when it is
//     feasible (every violation ≤ 1e-9·(1 + |bound|)), the KKT system residual is tiny and the
//     multipliers have the right signs (≥ −1e-9 for an active upper side, ≤ 1e-9 for a lower
//     side). If not, constraints with wrong-sign multipliers are removed and violated ones
//     added, and the KKT solve repeated (at most 8 rounds). If no round is accepted, Ipopt's own
//     point is returned (polished = false).
//  3. If neither Ipopt (Solve_Succeeded) nor the polish succeeded — this happens on degenerate
//     QPs whose equality constraints are linearly dependent — Ipopt is run once more with
//     tol 1e-8, mu_strategy monotone and fixed_variable_treatment relax_bounds, and polished.
//  `ok` means: Ipopt reported Solve_Succeeded, or a polished point passed the checks of 2.
//  `kkt` always holds the residuals of the returned point: check them for a certificate.
//
// Multiplier convention (OSQP-like, the same as the emitted solver):
//     H x + f + Aᵀ y_rows + y_bounds = 0,  y > 0 on an active upper side, y < 0 on a lower side.
#pragma once

#include <Eigen/Dense>

namespace mpcgen::reference {

constexpr double kNoBound = 1e20;  // |bound| >= kNoBound: the side does not exist

struct DenseQp {
  Eigen::MatrixXd H;  // n×n, symmetric positive (semi)definite
  Eigen::VectorXd f;  // n
  Eigen::MatrixXd A;  // m×n (m may be 0)
  Eigen::VectorXd lbA, ubA;  // m
  Eigen::VectorXd lb, ub;    // n
};

struct KktResiduals {
  double stationarity = 0;     // ‖Hx + f + Aᵀy_rows + y_bounds‖∞
  double primal = 0;           // max bound / row violation
  double complementarity = 0;  // max |y|·(slack of the side its sign selects)
  double sign = 0;             // max multiplier on a side that does not exist (wrong sign)
  double max() const;
};

struct IpoptQpResult {
  Eigen::VectorXd x;
  Eigen::VectorXd y_rows;    // m
  Eigen::VectorXd y_bounds;  // n
  double objective = 0;      // ½xᵀHx + fᵀx at x
  bool ok = false;           // Ipopt converged (Solve_Succeeded) or the polished point was accepted
  bool polished = false;     // x, y come from the active-set KKT polish
  int ipopt_status = 0;      // Ipopt::ApplicationReturnStatus
  int ipopt_iterations = 0;
  int active_count = 0;      // size of the active set used by the polish (0 if not polished)
  KktResiduals kkt;          // residuals of (x, y_rows, y_bounds)
};

// Ipopt's mu_oracle for the adaptive μ strategy (step 1 above).
enum class MuOracle { kProbing, kQualityFunction /* Ipopt's default */ };

// Solves the QP with Ipopt and polishes the result (see above). Never throws on solver failure:
// check `ok`.
IpoptQpResult solve_with_ipopt(const DenseQp& qp, double tol = 1e-12, MuOracle oracle = MuOracle::kProbing);

// KKT residuals of a candidate primal-dual point (OSQP sign convention).
KktResiduals kkt_residuals(const DenseQp& qp, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& y_rows, const Eigen::VectorXd& y_bounds);

double objective(const DenseQp& qp, const Eigen::VectorXd& x);

}  // namespace mpcgen::reference
