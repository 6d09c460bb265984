#include "mpc_reference.h"

namespace mpc_reference {

// x = [U; s]: the selector E_i with u_i = E_i x.
MatrixXd selector(const Problem& p, int nu, int n, int i) {
  MatrixXd E = MatrixXd::Zero(nu, n);
  E.block(0, control_step(p, i) * nu, nu, nu).setIdentity();
  return E;
}

// The dense QP of the problem over x = [U; shared slacks; elastic variables], for Ipopt.
Reference build(const Problem& p, const Data& d) {
  const int nx = static_cast<int>(d.x0.size()), nu = static_cast<int>(d.u_prev.size());
  const bool first_soft = p.rate.size() > 0 && p.rate_first_step == FirstStep::kSoft;
  const int ns_inputs = (p.bounds_soft ? 1 : 0) + (first_soft ? 1 : 0);
  const ExtraSlacks extra = extra_slacks(p, p.hc * nu + ns_inputs);
  const int ns = ns_inputs + extra.count;
  const int bound_slack = p.bounds_soft ? p.hc * nu : -1;
  const int first_slack = first_soft ? p.hc * nu + (p.bounds_soft ? 1 : 0) : -1;
  const int n = p.hc * nu + ns;
  MatrixXd H = MatrixXd::Zero(n, n);
  VectorXd f = VectorXd::Zero(n);
  auto add_square = [&](const MatrixXd& M, const VectorXd& offset, const MatrixXd& W) {  // (M x + offset)' W (M x + offset)
    H += 2 * M.transpose() * W * M;
    f += 2 * M.transpose() * W * offset;
  };
  // z_i = Z x + z_const, simulated forward.
  MatrixXd Z = MatrixXd::Zero(nx, n);
  VectorXd z_const = d.x0;
  std::vector<MatrixXd> Zs;
  std::vector<VectorXd> z_consts;
  for (int i = 0; i < p.hp; ++i) {
    Zs.push_back(Z);
    z_consts.push_back(z_const);
    const MatrixXd E = selector(p, nu, n, i);
    add_square(E, -d.uref[static_cast<std::size_t>(i)], stage_weight(p, i) * p.R);
    Z = (d.A[static_cast<std::size_t>(i)] * Z + d.B[static_cast<std::size_t>(i)] * E).eval();
    z_const = (d.A[static_cast<std::size_t>(i)] * z_const + d.c[static_cast<std::size_t>(i)]).eval();
    add_square(Z, z_const - d.zref[static_cast<std::size_t>(i + 1)], i + 1 == p.hp ? p.P : MatrixXd(stage_weight(p, i + 1) * p.Q));
  }
  if (p.S.rows() > 0) {
    for (int j = p.S_from_applied ? 0 : 1; j < p.hp; ++j) {
      const MatrixXd D = selector(p, nu, n, j) - (j > 0 ? selector(p, nu, n, j - 1) : MatrixXd::Zero(nu, n));
      add_square(D, j > 0 ? VectorXd::Zero(nu) : VectorXd(-d.u_prev), p.S);
    }
  }
  VectorXd lb = VectorXd::Constant(n, -mpcgen::reference::kNoBound), ub = VectorXd::Constant(n, mpcgen::reference::kNoBound);
  std::vector<VectorXd> rows;
  std::vector<double> lower, upper;
  struct ElasticRow {
    VectorXd a;
    double lower, upper;
    int soft_set;
    double penalty;
  };
  std::vector<ElasticRow> elastic_rows;  // given their variables once every row is known
  const SoftSetIndices sets = soft_set_indices(p);
  auto add_row = [&](const VectorXd& a, double lo, double hi, int slack, int per_row_set = -1, double penalty = 0) {
    if (per_row_set >= 0) {
      elastic_rows.push_back({a, lo, hi, per_row_set, penalty});
      return;
    }
    if (slack < 0) {
      rows.push_back(a);
      lower.push_back(lo);
      upper.push_back(hi);
      return;
    }
    VectorXd up = a, down = a;
    up(slack) = -1;  // a x - s <= hi
    down(slack) = 1;  // a x + s >= lo
    rows.push_back(up);
    lower.push_back(-mpcgen::reference::kNoBound);
    upper.push_back(hi);
    rows.push_back(down);
    lower.push_back(lo);
    upper.push_back(mpcgen::reference::kNoBound);
  };
  for (int j = 0; j < p.hc; ++j) {
    for (int q = 0; q < nu; ++q) {
      const int v = j * nu + q;
      if (p.u_lower.size() > 0) {
        if (p.bounds_soft) {
          VectorXd a = VectorXd::Zero(n);
          a(v) = 1;
          add_row(a, p.u_lower(q), p.u_upper(q), bound_slack);
        } else {
          lb(v) = p.u_lower(q);
          ub(v) = p.u_upper(q);
        }
      }
      if (p.rate.size() > 0 && !(j == 0 && p.rate_first_step == FirstStep::kFree)) {
        VectorXd a = VectorXd::Zero(n);
        a(v) = 1;
        double shift = 0;
        if (j > 0) a(v - nu) = -1;
        else shift = d.u_prev(q);
        const double limit = rate_scale(p, j) * p.rate(q);
        add_row(a, shift - limit, shift + limit, j == 0 && first_soft ? first_slack : -1);
      }
    }
  }
  auto penalise = [&](int slack, const Penalty& penalty) {
    if (slack < 0) return;
    H(slack, slack) += 2 * penalty.quadratic;
    f(slack) += penalty.linear;
    lb(slack) = 0;
  };
  // General rows on (z_i, u_i): (C Z_i + D E_i) x within the bounds less C z_const_i.
  for (int i = 0; i < p.hp; ++i) {
    for (std::size_t r = 0; r < p.row_has_inputs.size(); ++r) {
      if (i == 0 && !p.row_has_inputs[r]) continue;
      const auto row = static_cast<Eigen::Index>(r);
      const MatrixXd& C = d.C[static_cast<std::size_t>(i)];
      const MatrixXd& D = d.D[static_cast<std::size_t>(i)];
      const VectorXd a = (C.row(row) * Zs[static_cast<std::size_t>(i)] + D.row(row) * selector(p, nu, n, i)).transpose();
      const double shift = C.row(row).dot(z_consts[static_cast<std::size_t>(i)]);
      add_row(a, d.lower[static_cast<std::size_t>(i)](row) - shift, d.upper[static_cast<std::size_t>(i)](row) - shift, extra.general,
              p.general_penalty.per_row ? sets.general : -1, p.general_penalty.linear);
    }
  }
  // z_Hp = Z x + z_const after the loop.
  for (std::size_t k = 0; k < p.terminal_box_states.size(); ++k) {
    const int s = p.terminal_box_states[k];
    add_row(Z.row(s).transpose(), p.terminal_box_lower(static_cast<Eigen::Index>(k)) - z_const(s),
            p.terminal_box_upper(static_cast<Eigen::Index>(k)) - z_const(s), extra.terminal_box,
            p.terminal_box_penalty.per_row ? sets.terminal_box : -1, p.terminal_box_penalty.linear);
  }
  for (int r = 0; r < p.terminal_rows; ++r) {
    const double shift = d.terminal_C.row(r).dot(z_const);
    add_row((d.terminal_C.row(r) * Z).transpose(), d.terminal_lower(r) - shift, d.terminal_upper(r) - shift, extra.terminal_rows,
            p.terminal_rows_penalty.per_row ? sets.terminal_rows : -1, p.terminal_rows_penalty.linear);
  }
  for (int s : p.terminal_equal_states) {
    const double target = d.terminal_target.size() > 0 ? d.terminal_target(s) : d.zref[static_cast<std::size_t>(p.hp)](s);
    add_row(Z.row(s).transpose(), target - z_const(s), target - z_const(s), extra.terminal_equal,
            p.terminal_equal_penalty.per_row ? sets.terminal_equal : -1, p.terminal_equal_penalty.linear);
  }
  penalise(bound_slack, p.bounds_penalty);
  penalise(first_slack, p.first_step_penalty);
  penalise(extra.general, p.general_penalty);
  penalise(extra.terminal_box, p.terminal_box_penalty);
  penalise(extra.terminal_rows, p.terminal_rows_penalty);
  penalise(extra.terminal_equal, p.terminal_equal_penalty);

  Reference out;
  out.num_inputs = p.hc * nu;
  out.num_slacks = ns;
  // Per-row soft rows: one elastic variable v >= 0 per finite side, a x + v >= lower and
  // a x - v <= upper, costing rho v (the textbook elastic form of the exact L1 penalty).
  int n_all = n;
  for (const ElasticRow& e : elastic_rows) n_all += (e.lower > -mpcgen::reference::kNoBound / 2) + (e.upper < mpcgen::reference::kNoBound / 2);
  const int m = static_cast<int>(rows.size()) + static_cast<int>(2 * elastic_rows.size());
  out.qp = {MatrixXd::Zero(n_all, n_all), VectorXd::Zero(n_all), MatrixXd::Zero(m, n_all), VectorXd(m), VectorXd(m),
            VectorXd::Constant(n_all, -mpcgen::reference::kNoBound), VectorXd::Constant(n_all, mpcgen::reference::kNoBound)};
  out.qp.H.topLeftCorner(n, n) = H;
  out.qp.f.head(n) = f;
  out.qp.lb.head(n) = lb;
  out.qp.ub.head(n) = ub;
  int r = 0;
  for (; r < static_cast<int>(rows.size()); ++r) {
    out.qp.A.row(r).head(n) = rows[static_cast<std::size_t>(r)].transpose();
    out.qp.lbA(r) = lower[static_cast<std::size_t>(r)];
    out.qp.ubA(r) = upper[static_cast<std::size_t>(r)];
  }
  int v = n;
  for (const ElasticRow& e : elastic_rows) {
    for (int side = 0; side < 2; ++side) {
      const bool finite = side == 0 ? e.lower > -mpcgen::reference::kNoBound / 2 : e.upper < mpcgen::reference::kNoBound / 2;
      out.qp.A.row(r).head(n) = e.a.transpose();
      out.qp.lbA(r) = side == 0 ? e.lower : -mpcgen::reference::kNoBound;
      out.qp.ubA(r) = side == 0 ? mpcgen::reference::kNoBound : e.upper;
      if (finite) {
        out.qp.A(r, v) = side == 0 ? 1.0 : -1.0;
        out.qp.lb(v) = 0;
        out.qp.f(v) = e.penalty;
        out.elastic.push_back({v, e.soft_set, e.penalty});
        ++v;
      }
      ++r;
    }
  }
  return out;
}

// The MPC cost of docs/problem-format.md at inputs U and slacks s, by simulation.
double mpc_cost(const Problem& p, const Data& d, const VectorXd& x) {
  const int nu = static_cast<int>(d.u_prev.size());
  double cost = 0;
  VectorXd z = d.x0;
  auto u_at = [&](int i) { return VectorXd(x.segment(control_step(p, i) * nu, nu)); };
  for (int i = 0; i < p.hp; ++i) {
    const VectorXd u = u_at(i);
    const VectorXd du = u - d.uref[static_cast<std::size_t>(i)];
    cost += stage_weight(p, i) * du.dot(p.R * du);
    if (p.S.rows() > 0 && (i > 0 || p.S_from_applied)) {
      const VectorXd change = u - (i > 0 ? u_at(i - 1) : d.u_prev);
      cost += change.dot(p.S * change);
    }
    z = (d.A[static_cast<std::size_t>(i)] * z + d.B[static_cast<std::size_t>(i)] * u + d.c[static_cast<std::size_t>(i)]).eval();
    const VectorXd dz = z - d.zref[static_cast<std::size_t>(i + 1)];
    cost += i + 1 == p.hp ? dz.dot(p.P * dz) : stage_weight(p, i + 1) * dz.dot(p.Q * dz);
  }
  int slack = p.hc * nu;
  if (p.bounds_soft) {
    cost += p.bounds_penalty.linear * x(slack) + p.bounds_penalty.quadratic * x(slack) * x(slack);
    ++slack;
  }
  if (p.rate.size() > 0 && p.rate_first_step == FirstStep::kSoft) {
    cost += p.first_step_penalty.linear * x(slack) + p.first_step_penalty.quadratic * x(slack) * x(slack);
    ++slack;
  }
  const ExtraSlacks extra = extra_slacks(p, slack);
  const auto penalty = [&](int k, const Penalty& w) { return k < 0 ? 0.0 : w.linear * x(k) + w.quadratic * x(k) * x(k); };
  cost += penalty(extra.general, p.general_penalty) + penalty(extra.terminal_box, p.terminal_box_penalty) +
          penalty(extra.terminal_rows, p.terminal_rows_penalty) + penalty(extra.terminal_equal, p.terminal_equal_penalty);
  return cost;
}

}  // namespace mpc_reference
