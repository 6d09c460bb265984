// The NMPC reference: multiple-shooting NLP solved by Ipopt (see nmpc_solver.h).
#include "mpcbench/nmpc_solver.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "mpcbench/bench_driver.h"

namespace mpcbench {

namespace {

constexpr double kInf = 2e19;

std::vector<double> flat_matrix(const nlohmann::json& m, int rows, int cols, const std::string& what) {
  const auto& mat = m.at("matrix");
  if (static_cast<int>(mat.size()) != rows) throw std::runtime_error(what + ": wrong number of rows");
  std::vector<double> out;
  for (const auto& row : mat) {
    if (static_cast<int>(row.size()) != cols) throw std::runtime_error(what + ": wrong number of columns");
    for (const auto& v : row) out.push_back(v.get<double>());
  }
  return out;
}

int index_of(const std::vector<std::string>& names, const std::string& name, const std::string& what) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  throw std::runtime_error("manifest: unknown " + what + " '" + name + "'");
}

// One linear constraint row of the NLP: sum coef * w[col], bounds set per solve.
struct LinearRow {
  std::vector<int> cols;
  std::vector<double> coefs;
  const NmpcRow* def = nullptr;
  int stage = 0;  // rate: step j; state rows: stage i (1..Hp)
  int side = 0;   // 0: both sides (hard), 1: upper side with -s, 2: lower side with +s
};

}  // namespace

NmpcProblem load_nmpc_problem(const std::string& variant) {
  const std::string path = generated_dir() + "/" + variant + "/" + variant + ".json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("manifest not found: " + path);
  nlohmann::json j;
  in >> j;
  NmpcProblem p;
  p.name = variant;
  const auto states = j.at("states").get<std::vector<std::string>>();
  const auto inputs = j.at("inputs").get<std::vector<std::string>>();
  p.nx = static_cast<int>(states.size());
  p.nu = static_cast<int>(inputs.size());
  p.np = static_cast<int>(j.at("parameters").size());
  p.horizon = j.at("dimensions").at("horizon").get<int>();
  if (j.at("dimensions").at("control_horizon").get<int>() != p.horizon)
    throw std::runtime_error(variant + ": the NMPC reference needs Hc = Hp");
  const auto& cost = j.at("cost");
  // Terms this reference does not model: refuse rather than solve another problem.
  if (cost.contains("S")) throw std::runtime_error(variant + ": the NMPC reference has no input-change cost S");
  if (j.at("qp_layout").contains("first_step"))
    throw std::runtime_error(variant + ": the NMPC reference needs the first rate step against u_prev (first_step: applied)");
  p.Q = flat_matrix(cost.at("Q"), p.nx, p.nx, "Q");
  p.R = flat_matrix(cost.at("R"), p.nu, p.nu, "R");
  p.P = flat_matrix(cost.at("P"), p.nx, p.nx, "P");
  const auto& layout = j.at("qp_layout");
  p.u_lower = layout.at("input_box_lower").get<std::vector<double>>();
  p.u_upper = layout.at("input_box_upper").get<std::vector<double>>();
  for (const auto& r : layout.at("input_rows")) {
    const std::string kind = r.at("kind").get<std::string>();
    if (kind != "rate") throw std::runtime_error(variant + ": input row kind '" + kind + "' not supported");
    NmpcRow row;
    row.kind = NmpcRow::kRate;
    row.index = index_of(inputs, r.at("input").get<std::string>(), "input");
    row.lower = r.at("lower").get<double>();
    row.upper = r.at("upper").get<double>();
    row.slack = r.at("slack").get<int>();
    p.input_rows.push_back(row);
  }
  for (const auto& r : layout.at("state_rows")) {
    const std::string kind = r.at("kind").get<std::string>();
    NmpcRow row;
    if (kind == "tube") row.kind = NmpcRow::kTube;
    else if (kind == "bound") row.kind = NmpcRow::kBound;
    else throw std::runtime_error(variant + ": state row kind '" + kind + "' not supported");
    row.index = index_of(states, r.at("state").get<std::string>(), "state");
    row.lower = r.at("lower").get<double>();
    row.upper = r.at("upper").get<double>();
    row.slack = r.at("slack").get<int>();
    p.state_rows.push_back(row);
  }
  for (const auto& s : layout.at("slacks")) {
    p.slack_linear.push_back(s.at("linear_weight").get<double>());
    p.slack_quadratic.push_back(s.at("quadratic_weight").get<double>());
  }
  return p;
}

namespace {

class NmpcTnlp : public Ipopt::TNLP {
 public:
  NmpcTnlp(const NmpcProblem& p, bool gauss_newton) : p_(p), gauss_newton_(gauss_newton) {
    nx_ = p.nx;
    nu_ = p.nu;
    N_ = p.horizon;
    ns_ = static_cast<int>(p.slack_linear.size());
    block_ = nx_ + nu_;
    n_ = N_ * block_ + ns_;
    // Linear rows: rates per step, then state rows per stage.
    for (const auto& def : p.input_rows)
      for (int j = 0; j < N_; ++j) add_rows(def, j, [&](LinearRow& r) {
          r.cols.push_back(u_col(j, def.index));
          r.coefs.push_back(1.0);
          if (j > 0) {
            r.cols.push_back(u_col(j - 1, def.index));
            r.coefs.push_back(-1.0);
          }
        });
    for (const auto& def : p.state_rows)
      for (int i = 1; i <= N_; ++i) add_rows(def, i, [&](LinearRow& r) {
          r.cols.push_back(z_col(i, def.index));
          r.coefs.push_back(1.0);
        });
    m_ = N_ * nx_ + static_cast<int>(rows_.size());
    nnz_dyn_ = 0;
    for (int i = 0; i < N_; ++i) nnz_dyn_ += nx_ * ((i > 0 ? nx_ : 0) + nu_ + 1);
    nnz_lin_ = 0;
    for (const auto& r : rows_) nnz_lin_ += static_cast<int>(r.cols.size()) + (r.side != 0 ? 1 : 0);
    w_.assign(static_cast<std::size_t>(n_), 0.0);
    Jz_.resize(static_cast<std::size_t>(nx_ * nx_));
    Ju_.resize(static_cast<std::size_t>(nx_ * nu_));
  }

  int n() const { return n_; }
  int u_col(int i, int q) const { return i * block_ + q; }               // u_i, i = 0..N-1
  int z_col(int i, int k) const { return (i - 1) * block_ + nu_ + k; }   // z_i, i = 1..N
  int s_col(int k) const { return N_ * block_ + k; }

  const NmpcData* data = nullptr;
  std::vector<double> w_;  // initial point in, solution out
  bool have_solution = false;
  double objective = 0.0;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = nnz_dyn_ + nnz_lin_;
    nnz_h_lag = gauss_newton_ ? N_ * (nx_ * (nx_ + 1) / 2 + nu_ * (nu_ + 1) / 2) + ns_ : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (int k = 0; k < n_; ++k) {
      x_l[k] = -kInf;
      x_u[k] = kInf;
    }
    for (int i = 0; i < N_; ++i)
      for (int q = 0; q < nu_; ++q) {
        x_l[u_col(i, q)] = p_.u_lower[static_cast<std::size_t>(q)];
        x_u[u_col(i, q)] = p_.u_upper[static_cast<std::size_t>(q)];
      }
    for (int k = 0; k < ns_; ++k) x_l[s_col(k)] = 0.0;
    for (int r = 0; r < N_ * nx_; ++r) g_l[r] = g_u[r] = 0.0;
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      const LinearRow& r = rows_[k];
      const NmpcRow& d = *r.def;
      double offset = 0.0;
      if (d.kind == NmpcRow::kRate) {
        if (r.stage == 0) offset = data->u_prev[static_cast<std::size_t>(d.index)];
      } else if (d.kind == NmpcRow::kTube) {
        offset = data->zref[static_cast<std::size_t>(r.stage * nx_ + d.index)];
      }
      const double lo = d.lower + offset, hi = d.upper + offset;
      const std::size_t row = static_cast<std::size_t>(N_ * nx_) + k;
      g_l[row] = r.side == 1 ? -kInf : lo;
      g_u[row] = r.side == 2 ? kInf : hi;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x) std::copy(w_.begin(), w_.begin() + n, x);
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = cost(x, nullptr);
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    std::fill(grad, grad + n, 0.0);
    cost(x, grad);
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    std::vector<double> zn(static_cast<std::size_t>(nx_));
    for (int i = 0; i < N_; ++i) {
      p_.dynamics(z_ptr(x, i), x + u_col(i, 0), param(i), zn.data());
      for (int r = 0; r < nx_; ++r) g[i * nx_ + r] = x[z_col(i + 1, r)] - zn[static_cast<std::size_t>(r)];
    }
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      const LinearRow& r = rows_[k];
      double v = 0.0;
      for (std::size_t t = 0; t < r.cols.size(); ++t) v += r.coefs[t] * x[r.cols[t]];
      if (r.side == 1) v -= x[s_col(r.def->slack)];
      if (r.side == 2) v += x[s_col(r.def->slack)];
      g[static_cast<std::size_t>(N_ * nx_) + k] = v;
    }
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* irow,
                  Ipopt::Index* jcol, Ipopt::Number* values) override {
    int e = 0;
    if (values == nullptr) {
      for (int i = 0; i < N_; ++i)
        for (int r = 0; r < nx_; ++r) {
          const int row = i * nx_ + r;
          if (i > 0)
            for (int c = 0; c < nx_; ++c) irow[e] = row, jcol[e++] = z_col(i, c);
          for (int c = 0; c < nu_; ++c) irow[e] = row, jcol[e++] = u_col(i, c);
          irow[e] = row, jcol[e++] = z_col(i + 1, r);
        }
      for (std::size_t k = 0; k < rows_.size(); ++k) {
        const LinearRow& r = rows_[k];
        const int row = N_ * nx_ + static_cast<int>(k);
        for (int col : r.cols) irow[e] = row, jcol[e++] = col;
        if (r.side != 0) irow[e] = row, jcol[e++] = s_col(r.def->slack);
      }
      return true;
    }
    for (int i = 0; i < N_; ++i) {
      stage_jacobian(z_ptr(x, i), x + u_col(i, 0), param(i), i > 0);
      for (int r = 0; r < nx_; ++r) {
        if (i > 0)
          for (int c = 0; c < nx_; ++c) values[e++] = -Jz_[static_cast<std::size_t>(r * nx_ + c)];
        for (int c = 0; c < nu_; ++c) values[e++] = -Ju_[static_cast<std::size_t>(r * nu_ + c)];
        values[e++] = 1.0;
      }
    }
    for (const auto& r : rows_) {
      for (double c : r.coefs) values[e++] = c;
      if (r.side == 1) values[e++] = -1.0;
      if (r.side == 2) values[e++] = 1.0;
    }
    return true;
  }

  // Gauss-Newton: the cost's exact Hessian (lower triangle of each stage's R and Q / P block and
  // the slacks' 2q); the constraints' curvature (the multipliers' term) is left out.
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* irow, Ipopt::Index* jcol,
              Ipopt::Number* values) override {
    if (!gauss_newton_) return false;
    int e = 0;
    for (int i = 0; i < N_; ++i) {
      for (int a = 0; a < nu_; ++a)
        for (int b = 0; b <= a; ++b) {
          if (values) values[e++] = obj_factor * (p_.R[static_cast<std::size_t>(a * nu_ + b)] +
                                                  p_.R[static_cast<std::size_t>(b * nu_ + a)]);
          else irow[e] = u_col(i, a), jcol[e++] = u_col(i, b);
        }
      const std::vector<double>& W = i + 1 == N_ ? p_.P : p_.Q;
      for (int a = 0; a < nx_; ++a)
        for (int b = 0; b <= a; ++b) {
          if (values) values[e++] = obj_factor * (W[static_cast<std::size_t>(a * nx_ + b)] +
                                                  W[static_cast<std::size_t>(b * nx_ + a)]);
          else irow[e] = z_col(i + 1, a), jcol[e++] = z_col(i + 1, b);
        }
    }
    for (int k = 0; k < ns_; ++k) {
      if (values) values[e++] = obj_factor * 2.0 * p_.slack_quadratic[static_cast<std::size_t>(k)];
      else irow[e] = s_col(k), jcol[e++] = s_col(k);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number obj, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    w_.assign(x, x + n);
    objective = obj;
    have_solution = true;
  }

 private:
  template <class Fill>
  void add_rows(const NmpcRow& def, int stage, Fill fill) {
    LinearRow r;
    r.def = &def;
    r.stage = stage;
    fill(r);
    if (def.slack < 0) {
      rows_.push_back(r);
    } else {
      // Relaxed by s on both sides, as two one-sided rows (the emitted solver's bound_row).
      r.side = 1;
      rows_.push_back(r);
      r.side = 2;
      rows_.push_back(r);
    }
  }

  const double* param(int i) const {
    return data->param.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(std::max(p_.np, 1));
  }
  const double* z_ptr(const double* x, int i) const { return i == 0 ? data->x0.data() : x + z_col(i, 0); }

  // MPC cost at x; adds its gradient to grad if given.
  double cost(const double* x, double* grad) const {
    double f = 0.0;
    std::vector<double> d(static_cast<std::size_t>(std::max(nx_, nu_)));
    for (int i = 1; i <= N_; ++i) {
      const std::vector<double>& W = i == N_ ? p_.P : p_.Q;
      for (int k = 0; k < nx_; ++k)
        d[static_cast<std::size_t>(k)] = x[z_col(i, k)] - data->zref[static_cast<std::size_t>(i * nx_ + k)];
      f += quadratic(W, d.data(), nx_, grad ? grad + z_col(i, 0) : nullptr);
    }
    for (int i = 0; i < N_; ++i) {
      for (int q = 0; q < nu_; ++q)
        d[static_cast<std::size_t>(q)] = x[u_col(i, q)] - data->uref[static_cast<std::size_t>(i * nu_ + q)];
      f += quadratic(p_.R, d.data(), nu_, grad ? grad + u_col(i, 0) : nullptr);
    }
    for (int k = 0; k < ns_; ++k) {
      const double s = x[s_col(k)], rho = p_.slack_linear[static_cast<std::size_t>(k)],
                   q = p_.slack_quadratic[static_cast<std::size_t>(k)];
      f += rho * s + q * s * s;
      if (grad) grad[s_col(k)] += rho + 2.0 * q * s;
    }
    return f;
  }

  static double quadratic(const std::vector<double>& W, const double* d, int n, double* grad) {
    double f = 0.0;
    for (int a = 0; a < n; ++a) {
      double wd = 0.0;
      for (int b = 0; b < n; ++b) wd += W[static_cast<std::size_t>(a * n + b)] * d[b];
      f += d[a] * wd;
    }
    if (grad)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          grad[a] += (W[static_cast<std::size_t>(a * n + b)] + W[static_cast<std::size_t>(b * n + a)]) * d[b];
    return f;
  }

  // Central finite differences of g at (z, u, p): Jz_ (if with_z) and Ju_, row-major.
  void stage_jacobian(const double* z, const double* u, const double* p, bool with_z) {
    static const double kStep = std::cbrt(std::numeric_limits<double>::epsilon());
    std::vector<double> zz(z, z + nx_), uu(u, u + nu_), gp(static_cast<std::size_t>(nx_)),
        gm(static_cast<std::size_t>(nx_));
    if (with_z)
      for (int c = 0; c < nx_; ++c) {
        const double x0 = zz[static_cast<std::size_t>(c)], h = kStep * std::max(1.0, std::fabs(x0));
        zz[static_cast<std::size_t>(c)] = x0 + h;
        p_.dynamics(zz.data(), uu.data(), p, gp.data());
        zz[static_cast<std::size_t>(c)] = x0 - h;
        p_.dynamics(zz.data(), uu.data(), p, gm.data());
        zz[static_cast<std::size_t>(c)] = x0;
        for (int r = 0; r < nx_; ++r)
          Jz_[static_cast<std::size_t>(r * nx_ + c)] =
              (gp[static_cast<std::size_t>(r)] - gm[static_cast<std::size_t>(r)]) / (2.0 * h);
      }
    for (int c = 0; c < nu_; ++c) {
      const double x0 = uu[static_cast<std::size_t>(c)], h = kStep * std::max(1.0, std::fabs(x0));
      uu[static_cast<std::size_t>(c)] = x0 + h;
      p_.dynamics(zz.data(), uu.data(), p, gp.data());
      uu[static_cast<std::size_t>(c)] = x0 - h;
      p_.dynamics(zz.data(), uu.data(), p, gm.data());
      uu[static_cast<std::size_t>(c)] = x0;
      for (int r = 0; r < nx_; ++r)
        Ju_[static_cast<std::size_t>(r * nu_ + c)] =
            (gp[static_cast<std::size_t>(r)] - gm[static_cast<std::size_t>(r)]) / (2.0 * h);
    }
  }

  const NmpcProblem& p_;
  bool gauss_newton_;
  int nx_, nu_, N_, ns_, block_, n_, m_, nnz_dyn_, nnz_lin_;
  std::vector<LinearRow> rows_;
  std::vector<double> Jz_, Ju_;
};

}  // namespace

struct NmpcSolver::Impl {
  NmpcProblem problem;
  NmpcSettings settings;
  Ipopt::SmartPtr<NmpcTnlp> nlp;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  NmpcResult result;
  bool warm = false;
};

NmpcSolver::NmpcSolver(NmpcProblem problem, NmpcSettings settings) : impl_(std::make_unique<Impl>()) {
  impl_->problem = std::move(problem);
  impl_->settings = settings;
  const NmpcProblem& p = impl_->problem;
  if (!p.dynamics) throw std::invalid_argument("NmpcSolver: no dynamics");
  if (p.nx <= 0 || p.nu <= 0 || p.horizon <= 0) throw std::invalid_argument("NmpcSolver: bad sizes");
  impl_->nlp = new NmpcTnlp(impl_->problem, settings.gauss_newton);
  impl_->app = IpoptApplicationFactory();
  auto opt = impl_->app->Options();
  opt->SetStringValue("sb", "yes");
  opt->SetIntegerValue("print_level", settings.print_level);
  opt->SetStringValue("hessian_approximation", settings.gauss_newton ? "exact" : "limited-memory");
  if (settings.gauss_newton) opt->SetStringValue("hessian_constant", "yes");
  opt->SetNumericValue("tol", settings.tol);
  opt->SetNumericValue("constr_viol_tol", 1e-8);
  opt->SetIntegerValue("max_iter", settings.max_iter);
  opt->SetNumericValue("max_cpu_time", settings.max_cpu_time);
  opt->SetStringValue("mu_strategy", "adaptive");
  if (settings.print_level >= 5) opt->SetStringValue("print_timing_statistics", "yes");
  opt->SetNumericValue("nlp_lower_bound_inf", -1e19);
  opt->SetNumericValue("nlp_upper_bound_inf", 1e19);
  if (impl_->app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("NmpcSolver: Ipopt failed to initialise");
}

NmpcSolver::~NmpcSolver() = default;

const NmpcProblem& NmpcSolver::problem() const { return impl_->problem; }

void NmpcSolver::reset() { impl_->warm = false; }

const NmpcResult& NmpcSolver::solve(const NmpcData& data) {
  Impl& s = *impl_;
  const NmpcProblem& p = s.problem;
  NmpcTnlp& nlp = *s.nlp;
  const int nx = p.nx, nu = p.nu, N = p.horizon, np = std::max(p.np, 1);
  const int ns = static_cast<int>(p.slack_linear.size());
  nlp.data = &data;
  std::vector<double>& w = nlp.w_;
  std::vector<double> zn(static_cast<std::size_t>(nx));
  if (s.warm && s.settings.warm_start) {
    // Shift by one stage: u_i <- u_{i+1}, z_i <- z_{i+1}; the last stage repeats u_{N-1} and
    // extends z by g(z_N, u_{N-1}, p_{N-1}).
    const std::vector<double> old = w;
    for (int i = 0; i < N; ++i) {
      const int src = std::min(i + 1, N - 1);
      for (int q = 0; q < nu; ++q) w[nlp.u_col(i, q)] = old[nlp.u_col(src, q)];
    }
    for (int i = 1; i < N; ++i)
      for (int k = 0; k < nx; ++k) w[nlp.z_col(i, k)] = old[nlp.z_col(i + 1, k)];
    p.dynamics(&old[nlp.z_col(N, 0)], &old[nlp.u_col(N - 1, 0)], data.param.data() + (N - 1) * np, zn.data());
    for (int k = 0; k < nx; ++k) w[nlp.z_col(N, k)] = zn[static_cast<std::size_t>(k)];
  } else {
    // Cold: the reference inputs (clipped to the box) and the states they produce from x0.
    std::vector<double> z = data.x0;
    for (int i = 0; i < N; ++i) {
      for (int q = 0; q < nu; ++q)
        w[nlp.u_col(i, q)] = std::min(std::max(data.uref[static_cast<std::size_t>(i * nu + q)],
                                               p.u_lower[static_cast<std::size_t>(q)]),
                                      p.u_upper[static_cast<std::size_t>(q)]);
      p.dynamics(z.data(), &w[nlp.u_col(i, 0)], data.param.data() + i * np, zn.data());
      z = zn;
      for (int k = 0; k < nx; ++k) w[nlp.z_col(i + 1, k)] = z[static_cast<std::size_t>(k)];
    }
    for (int k = 0; k < ns; ++k) w[nlp.s_col(k)] = 0.0;
  }

  nlp.have_solution = false;
  const Ipopt::ApplicationReturnStatus status = s.app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(s.nlp)));
  NmpcResult& r = s.result;
  r.ipopt_status = static_cast<int>(status);
  r.ok = nlp.have_solution && (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level);
  r.iterations = Ipopt::IsValid(s.app->Statistics()) ? s.app->Statistics()->IterationCount() : 0;
  r.objective = nlp.objective;
  r.u.assign(static_cast<std::size_t>(N * nu), 0.0);
  r.z.assign(static_cast<std::size_t>((N + 1) * nx), 0.0);
  r.slack.assign(static_cast<std::size_t>(ns), 0.0);
  for (int k = 0; k < nx; ++k) r.z[static_cast<std::size_t>(k)] = data.x0[static_cast<std::size_t>(k)];
  for (int i = 0; i < N; ++i) {
    for (int q = 0; q < nu; ++q) r.u[static_cast<std::size_t>(i * nu + q)] = w[nlp.u_col(i, q)];
    for (int k = 0; k < nx; ++k) r.z[static_cast<std::size_t>((i + 1) * nx + k)] = w[nlp.z_col(i + 1, k)];
  }
  for (int k = 0; k < ns; ++k) r.slack[static_cast<std::size_t>(k)] = w[nlp.s_col(k)];
  // Warm-start the next solve from this point only if it is finite.
  s.warm = nlp.have_solution && std::all_of(w.begin(), w.end(), [](double v) { return std::isfinite(v); });
  nlp.data = nullptr;
  return r;
}

}  // namespace mpcbench
