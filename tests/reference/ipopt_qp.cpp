#include "ipopt_qp.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mpcgen::reference {
namespace {

bool finite_side(double v) { return v > -kNoBound && v < kNoBound; }

// The QP as an Ipopt TNLP: objective ½xᵀHx + fᵀx, constraints g(x) = A x with bounds lbA/ubA.
class QpTnlp : public Ipopt::TNLP {
 public:
  explicit QpTnlp(const DenseQp& qp) : qp_(qp) {
    const int n = static_cast<int>(qp.f.size());
    const int m = static_cast<int>(qp.A.rows());
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j)
        if (qp.A(i, j) != 0.0) {
          jac_rows_.push_back(i);
          jac_cols_.push_back(j);
        }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j)
        if (qp.H(i, j) != 0.0 || i == j) {
          hess_rows_.push_back(i);
          hess_cols_.push_back(j);
        }
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = static_cast<Ipopt::Index>(qp_.f.size());
    m = static_cast<Ipopt::Index>(qp_.A.rows());
    nnz_jac_g = static_cast<Ipopt::Index>(jac_rows_.size());
    nnz_h_lag = static_cast<Ipopt::Index>(hess_rows_.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = finite_side(qp_.lb[i]) ? qp_.lb[i] : -2e19;
      x_u[i] = finite_side(qp_.ub[i]) ? qp_.ub[i] : 2e19;
    }
    for (Ipopt::Index i = 0; i < m; ++i) {
      g_l[i] = finite_side(qp_.lbA[i]) ? qp_.lbA[i] : -2e19;
      g_u[i] = finite_side(qp_.ubA[i]) ? qp_.ubA[i] : 2e19;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                          Ipopt::Number*) override {
    if (init_z || init_lambda) return false;  // only x is initialised (default Ipopt options)
    if (!init_x) return true;
    for (Ipopt::Index i = 0; i < n; ++i) {
      double v = 0.0;
      if (finite_side(qp_.lb[i])) v = std::max(v, qp_.lb[i]);
      if (finite_side(qp_.ub[i])) v = std::min(v, qp_.ub[i]);
      x[i] = v;
    }
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    obj_value = 0.5 * xv.dot(qp_.H * xv) + qp_.f.dot(xv);
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::Map<Eigen::VectorXd>(grad, n) = qp_.H * xv + qp_.f;
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    if (m == 0) return true;
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::Map<Eigen::VectorXd>(g, m) = qp_.A * xv;
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index nele,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (Ipopt::Index k = 0; k < nele; ++k) {
        rows[k] = jac_rows_[static_cast<size_t>(k)];
        cols[k] = jac_cols_[static_cast<size_t>(k)];
      }
    } else {
      for (Ipopt::Index k = 0; k < nele; ++k)
        values[k] = qp_.A(jac_rows_[static_cast<size_t>(k)], jac_cols_[static_cast<size_t>(k)]);
    }
    return true;
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index nele, Ipopt::Index* rows,
              Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (Ipopt::Index k = 0; k < nele; ++k) {
        rows[k] = hess_rows_[static_cast<size_t>(k)];
        cols[k] = hess_cols_[static_cast<size_t>(k)];
      }
    } else {
      for (Ipopt::Index k = 0; k < nele; ++k)
        values[k] = obj_factor * qp_.H(hess_rows_[static_cast<size_t>(k)],
                                       hess_cols_[static_cast<size_t>(k)]);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    // Ipopt: ∇f + ∇g λ − z_L + z_U = 0  ⇒  y_rows = λ, y_bounds = z_U − z_L.
    y_bounds_ = Eigen::Map<const Eigen::VectorXd>(z_U, n) - Eigen::Map<const Eigen::VectorXd>(z_L, n);
    y_rows_ = m > 0 ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(lambda, m))
                    : Eigen::VectorXd(0);
    have_solution_ = true;
  }

  bool have_solution_ = false;
  Eigen::VectorXd x_, y_rows_, y_bounds_;

 private:
  const DenseQp& qp_;
  std::vector<Ipopt::Index> jac_rows_, jac_cols_, hess_rows_, hess_cols_;
};

// One active constraint of the polish: row index (or n + variable index), side and value.
struct ActiveSide {
  int group;   // < m: general row, >= m: bound of variable group − m
  int side;    // −1 lower, +1 upper, 0 equality
  double value;
};

double row_value(const DenseQp& qp, int group, const Eigen::VectorXd& x) {
  const int m = static_cast<int>(qp.A.rows());
  return group < m ? qp.A.row(group).dot(x) : x[group - m];
}

// Solves the equality-constrained KKT system for the given active sides. Returns false if the
// system could not be solved accurately.
bool solve_kkt(const DenseQp& qp, const std::vector<ActiveSide>& active, Eigen::VectorXd& x,
               Eigen::VectorXd& y_active) {
  const int n = static_cast<int>(qp.f.size());
  const int m = static_cast<int>(qp.A.rows());
  const int q = static_cast<int>(active.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + q, n + q);
  Eigen::VectorXd rhs(n + q);
  K.topLeftCorner(n, n) = qp.H;
  rhs.head(n) = -qp.f;
  for (int k = 0; k < q; ++k) {
    const int g = active[k].group;
    if (g < m) {
      K.block(0, n + k, n, 1) = qp.A.row(g).transpose();
      K.block(n + k, 0, 1, n) = qp.A.row(g);
    } else {
      K(g - m, n + k) = 1.0;
      K(n + k, g - m) = 1.0;
    }
    rhs[n + k] = active[k].value;
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
  const Eigen::VectorXd sol = lu.solve(rhs);
  if (!sol.allFinite()) return false;
  const double scale = 1.0 + rhs.lpNorm<Eigen::Infinity>() + K.lpNorm<Eigen::Infinity>() * sol.lpNorm<Eigen::Infinity>();
  if ((K * sol - rhs).lpNorm<Eigen::Infinity>() > 1e-12 * scale) return false;
  x = sol.head(n);
  y_active = sol.tail(q);
  return true;
}

// Polishes (x, y_rows, y_bounds) in place. Returns true when an accepted KKT point was found.
bool polish(const DenseQp& qp, Eigen::VectorXd& x, Eigen::VectorXd& y_rows,
            Eigen::VectorXd& y_bounds, int& active_count) {
  const int n = static_cast<int>(qp.f.size());
  const int m = static_cast<int>(qp.A.rows());
  auto lower = [&](int g) { return g < m ? qp.lbA[g] : qp.lb[g - m]; };
  auto upper = [&](int g) { return g < m ? qp.ubA[g] : qp.ub[g - m]; };
  auto multiplier = [&](int g) { return g < m ? y_rows[g] : y_bounds[g - m]; };

  // Initial active set from Ipopt's point: multiplier magnitude vs slack.
  std::vector<int> state(static_cast<size_t>(n + m), 0);  // −1 lower, +1 upper, 2 equality
  for (int g = 0; g < n + m; ++g) {
    const double lo = lower(g), hi = upper(g), v = row_value(qp, g, x), y = multiplier(g);
    if (finite_side(lo) && finite_side(hi) && lo == hi) state[static_cast<size_t>(g)] = 2;
    else if (finite_side(hi) && y > 0 && y > hi - v) state[static_cast<size_t>(g)] = 1;
    else if (finite_side(lo) && y < 0 && -y > v - lo) state[static_cast<size_t>(g)] = -1;
  }

  for (int round = 0; round < 8; ++round) {
    std::vector<ActiveSide> active;
    for (int g = 0; g < n + m; ++g) {
      const int s = state[static_cast<size_t>(g)];
      if (s == 2) active.push_back({g, 0, lower(g)});
      else if (s == 1) active.push_back({g, 1, upper(g)});
      else if (s == -1) active.push_back({g, -1, lower(g)});
    }
    Eigen::VectorXd xp, ya;
    if (!solve_kkt(qp, active, xp, ya)) return false;

    bool changed = false;
    // Wrong-sign multipliers: release those constraints.
    for (size_t k = 0; k < active.size(); ++k) {
      const double y = ya[static_cast<Eigen::Index>(k)];
      if ((active[k].side == 1 && y < -1e-9) || (active[k].side == -1 && y > 1e-9)) {
        state[static_cast<size_t>(active[k].group)] = 0;
        changed = true;
      }
    }
    // Violated constraints: activate them.
    for (int g = 0; g < n + m; ++g) {
      if (state[static_cast<size_t>(g)] != 0) continue;
      const double lo = lower(g), hi = upper(g), v = row_value(qp, g, xp);
      if (finite_side(hi) && v - hi > 1e-9 * (1.0 + std::fabs(hi))) {
        state[static_cast<size_t>(g)] = 1;
        changed = true;
      } else if (finite_side(lo) && lo - v > 1e-9 * (1.0 + std::fabs(lo))) {
        state[static_cast<size_t>(g)] = -1;
        changed = true;
      }
    }
    if (changed) continue;

    x = xp;
    y_rows = Eigen::VectorXd::Zero(m);
    y_bounds = Eigen::VectorXd::Zero(n);
    for (size_t k = 0; k < active.size(); ++k) {
      const int g = active[k].group;
      if (g < m) y_rows[g] += ya[static_cast<Eigen::Index>(k)];
      else y_bounds[g - m] += ya[static_cast<Eigen::Index>(k)];
    }
    active_count = static_cast<int>(active.size());
    return true;
  }
  return false;
}

}  // namespace

double KktResiduals::max() const {
  return std::max(std::max(stationarity, primal), std::max(complementarity, sign));
}

double objective(const DenseQp& qp, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(qp.H * x) + qp.f.dot(x);
}

KktResiduals kkt_residuals(const DenseQp& qp, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& y_rows, const Eigen::VectorXd& y_bounds) {
  const int n = static_cast<int>(qp.f.size());
  const int m = static_cast<int>(qp.A.rows());
  KktResiduals r;
  Eigen::VectorXd grad = qp.H * x + qp.f + y_bounds;
  if (m > 0) grad += qp.A.transpose() * y_rows;
  r.stationarity = grad.lpNorm<Eigen::Infinity>();
  for (int g = 0; g < n + m; ++g) {
    const double lo = g < m ? qp.lbA[g] : qp.lb[g - m];
    const double hi = g < m ? qp.ubA[g] : qp.ub[g - m];
    const double y = g < m ? y_rows[g] : y_bounds[g - m];
    const double v = row_value(qp, g, x);
    if (finite_side(lo)) r.primal = std::max(r.primal, lo - v);
    if (finite_side(hi)) r.primal = std::max(r.primal, v - hi);
    if (y > 0) {
      if (finite_side(hi)) r.complementarity = std::max(r.complementarity, y * std::fabs(hi - v));
      else r.sign = std::max(r.sign, y);
    } else if (y < 0) {
      if (finite_side(lo)) r.complementarity = std::max(r.complementarity, -y * std::fabs(v - lo));
      else r.sign = std::max(r.sign, -y);
    }
  }
  return r;
}

namespace {

IpoptQpResult ipopt_attempt(const DenseQp& qp, double tol, bool retry, MuOracle oracle) {
  IpoptQpResult result;
  Ipopt::SmartPtr<QpTnlp> nlp = new QpTnlp(qp);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetNumericValue("tol", tol);
  const double abs_tol = std::max(tol, 1e-12);
  app->Options()->SetNumericValue("dual_inf_tol", abs_tol);
  app->Options()->SetNumericValue("constr_viol_tol", abs_tol);
  app->Options()->SetNumericValue("compl_inf_tol", abs_tol);
  app->Options()->SetIntegerValue("acceptable_iter", 0);
  app->Options()->SetNumericValue("acceptable_tol", tol);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetStringValue("mu_strategy", retry ? "monotone" : "adaptive");
  if (!retry) app->Options()->SetStringValue("mu_oracle", oracle == MuOracle::kProbing ? "probing" : "quality-function");
  // Retry: fixed variables (lb == ub) stay variables with slightly relaxed bounds, which keeps
  // Ipopt's Jacobian regular when equality rows become dependent once they are removed.
  if (retry) app->Options()->SetStringValue("fixed_variable_treatment", "relax_bounds");
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetIntegerValue("max_iter", 3000);
  app->Options()->SetNumericValue("nlp_lower_bound_inf", -1e19);
  app->Options()->SetNumericValue("nlp_upper_bound_inf", 1e19);

  const int n = static_cast<int>(qp.f.size());
  const int m = static_cast<int>(qp.A.rows());
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  result.ipopt_status = static_cast<int>(status);
  if (Ipopt::IsValid(app->Statistics())) result.ipopt_iterations = app->Statistics()->IterationCount();

  if (nlp->have_solution_) {
    result.x = nlp->x_;
    result.y_rows = nlp->y_rows_;
    result.y_bounds = nlp->y_bounds_;
  } else {
    result.x = Eigen::VectorXd::Zero(n);
    result.y_rows = Eigen::VectorXd::Zero(m);
    result.y_bounds = Eigen::VectorXd::Zero(n);
  }
  if (nlp->have_solution_ && result.x.allFinite()) {
    Eigen::VectorXd x = result.x, yr = result.y_rows, yb = result.y_bounds;
    int active_count = 0;
    // The polish guesses the active set from Ipopt's point; on a degenerate QP the guess can be
    // wrong, so its point is kept only when it is the better KKT point.
    if (polish(qp, x, yr, yb, active_count) &&
        kkt_residuals(qp, x, yr, yb).max() <= kkt_residuals(qp, result.x, result.y_rows, result.y_bounds).max()) {
      result.x = x;
      result.y_rows = yr;
      result.y_bounds = yb;
      result.polished = true;
      result.active_count = active_count;
    }
  }
  result.ok = result.polished || status == Ipopt::Solve_Succeeded;
  result.objective = objective(qp, result.x);
  result.kkt = kkt_residuals(qp, result.x, result.y_rows, result.y_bounds);
  return result;
}

}  // namespace

IpoptQpResult solve_with_ipopt(const DenseQp& qp, double tol, MuOracle oracle) {
  IpoptQpResult result = ipopt_attempt(qp, tol, false, oracle);
  // Degenerate QPs (dependent equality constraints, fixed variables) can make Ipopt fail before
  // it is close enough for the polish; one retry with tol 1e-8, monotone μ and relaxed fixed
  // variables (the polish restores full accuracy).
  if (!result.ok && tol < 1e-8) {
    IpoptQpResult retry = ipopt_attempt(qp, 1e-8, true, oracle);
    if (retry.ok) {
      retry.ipopt_iterations += result.ipopt_iterations;
      return retry;
    }
  }
  return result;
}

}  // namespace mpcgen::reference
