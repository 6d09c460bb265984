// The MPC problem of a linear-model solver written out the textbook way: a dense QP in the
// absolute inputs U = [u_0; ...; u_{Hc-1}] (and one variable per slack), built from the
// problem's definition in docs/problem-format.md with explicit prediction matrices. It shares
// nothing with the emitted condensing (which works in deviations w_j = u_j - uref_j), so
// solving it with Ipopt is an independent reference for the emitted solvers' solutions.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <vector>

#include "ipopt_qp.h"

namespace mpc_reference {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Penalty {
  double linear = 0, quadratic = 0;  // rho s + q s^2
};

enum class FirstStep { kApplied, kFree, kSoft };

struct Problem {
  int hp = 0, hc = 0;
  MatrixXd Q, R, P, S;                     // S with no rows: no input-change cost
  bool S_from_applied = true;              // the change u_0 - u_prev is weighted
  VectorXd u_lower, u_upper;               // absolute input bounds (empty: none)
  bool bounds_soft = false;                // one shared slack for all input-bound rows
  Penalty bounds_penalty;
  VectorXd rate;                           // |u_j - u_{j-1}| <= rate (empty: none)
  FirstStep rate_first_step = FirstStep::kApplied;
  Penalty first_step_penalty;              // its own slack when kSoft
};

struct Data {
  std::vector<MatrixXd> A, B;  // hp stages
  std::vector<VectorXd> c;
  VectorXd x0, u_prev;
  std::vector<VectorXd> zref;  // hp + 1
  std::vector<VectorXd> uref;  // hp
};

struct Reference {
  mpcgen::reference::DenseQp qp;
  int num_inputs = 0;   // the first hc * nu variables are U
  int num_slacks = 0;   // then the slacks
};

inline int control_step(const Problem& p, int i) { return std::min(i, p.hc - 1); }

// x = [U; s]: the selector E_i with u_i = E_i x.
inline MatrixXd selector(const Problem& p, int nu, int n, int i) {
  MatrixXd E = MatrixXd::Zero(nu, n);
  E.block(0, control_step(p, i) * nu, nu, nu).setIdentity();
  return E;
}

inline Reference build(const Problem& p, const Data& d) {
  const int nx = static_cast<int>(d.x0.size()), nu = static_cast<int>(d.u_prev.size());
  const bool first_soft = p.rate.size() > 0 && p.rate_first_step == FirstStep::kSoft;
  const int ns = (p.bounds_soft ? 1 : 0) + (first_soft ? 1 : 0);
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
  for (int i = 0; i < p.hp; ++i) {
    const MatrixXd E = selector(p, nu, n, i);
    add_square(E, -d.uref[static_cast<std::size_t>(i)], p.R);
    Z = (d.A[static_cast<std::size_t>(i)] * Z + d.B[static_cast<std::size_t>(i)] * E).eval();
    z_const = (d.A[static_cast<std::size_t>(i)] * z_const + d.c[static_cast<std::size_t>(i)]).eval();
    add_square(Z, z_const - d.zref[static_cast<std::size_t>(i + 1)], i + 1 == p.hp ? p.P : p.Q);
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
  auto add_row = [&](const VectorXd& a, double lo, double hi, int slack) {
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
        add_row(a, shift - p.rate(q), shift + p.rate(q), j == 0 && first_soft ? first_slack : -1);
      }
    }
  }
  auto penalise = [&](int slack, const Penalty& penalty) {
    if (slack < 0) return;
    H(slack, slack) += 2 * penalty.quadratic;
    f(slack) += penalty.linear;
    lb(slack) = 0;
  };
  penalise(bound_slack, p.bounds_penalty);
  penalise(first_slack, p.first_step_penalty);

  Reference out;
  out.num_inputs = p.hc * nu;
  out.num_slacks = ns;
  const int m = static_cast<int>(rows.size());
  out.qp = {H, f, MatrixXd(m, n), VectorXd(m), VectorXd(m), lb, ub};
  for (int r = 0; r < m; ++r) {
    out.qp.A.row(r) = rows[static_cast<std::size_t>(r)].transpose();
    out.qp.lbA(r) = lower[static_cast<std::size_t>(r)];
    out.qp.ubA(r) = upper[static_cast<std::size_t>(r)];
  }
  return out;
}

// The MPC cost of docs/problem-format.md at inputs U and slacks s, by simulation.
inline double mpc_cost(const Problem& p, const Data& d, const VectorXd& x) {
  const int nu = static_cast<int>(d.u_prev.size());
  double cost = 0;
  VectorXd z = d.x0;
  auto u_at = [&](int i) { return VectorXd(x.segment(control_step(p, i) * nu, nu)); };
  for (int i = 0; i < p.hp; ++i) {
    const VectorXd u = u_at(i);
    const VectorXd du = u - d.uref[static_cast<std::size_t>(i)];
    cost += du.dot(p.R * du);
    if (p.S.rows() > 0 && (i > 0 || p.S_from_applied)) {
      const VectorXd change = u - (i > 0 ? u_at(i - 1) : d.u_prev);
      cost += change.dot(p.S * change);
    }
    z = (d.A[static_cast<std::size_t>(i)] * z + d.B[static_cast<std::size_t>(i)] * u + d.c[static_cast<std::size_t>(i)]).eval();
    const VectorXd dz = z - d.zref[static_cast<std::size_t>(i + 1)];
    cost += dz.dot((i + 1 == p.hp ? p.P : p.Q) * dz);
  }
  int slack = p.hc * nu;
  if (p.bounds_soft) {
    cost += p.bounds_penalty.linear * x(slack) + p.bounds_penalty.quadratic * x(slack) * x(slack);
    ++slack;
  }
  if (p.rate.size() > 0 && p.rate_first_step == FirstStep::kSoft) {
    cost += p.first_step_penalty.linear * x(slack) + p.first_step_penalty.quadratic * x(slack) * x(slack);
  }
  return cost;
}

}  // namespace mpc_reference
