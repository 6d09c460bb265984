#include "dense_reference.h"

#include <algorithm>

namespace dense_reference {

Condensed condense(const std::vector<Stage>& stages, const VectorXd& dz0, const MatrixXd& Q,
                    const MatrixXd& R, const MatrixXd& P, int hc, const std::vector<VectorXd>& held,
                    const std::vector<double>& stage_weight) {
  const int hp = static_cast<int>(stages.size());
  const int nx = static_cast<int>(dz0.size());
  const int nu = static_cast<int>(R.rows());
  // transition(i, j) = A_{i-1} ... A_j (identity when i == j).
  auto transition = [&](int i, int j) {
    MatrixXd T = MatrixXd::Identity(nx, nx);
    for (int k = j; k < i; ++k) T = stages[static_cast<std::size_t>(k)].A * T;
    return T;
  };
  MatrixXd Sb = MatrixXd::Zero(hp * nx, hp * nu);
  VectorXd free = VectorXd::Zero(hp * nx);
  for (int i = 1; i <= hp; ++i) {
    free.segment((i - 1) * nx, nx) = transition(i, 0) * dz0;
    for (int j = 0; j < i; ++j) {
      Sb.block((i - 1) * nx, j * nu, nx, nu) = transition(i, j + 1) * stages[static_cast<std::size_t>(j)].B;
      free.segment((i - 1) * nx, nx) += transition(i, j + 1) * stages[static_cast<std::size_t>(j)].c;
    }
  }
  Condensed out;
  out.M = MatrixXd::Zero(hp * nu, hc * nu);
  out.offset = VectorXd::Zero(hp * nu);
  for (int i = 0; i < hp; ++i) {
    out.M.block(i * nu, std::min(i, hc - 1) * nu, nu, nu) = MatrixXd::Identity(nu, nu);
    out.offset.segment(i * nu, nu) = held[static_cast<std::size_t>(i)];
  }
  out.Gamma = Sb * out.M;
  out.free = free + Sb * out.offset;
  MatrixXd Qbar = MatrixXd::Zero(hp * nx, hp * nx);
  auto weight = [&stage_weight](int i) { return stage_weight.empty() ? 1.0 : stage_weight[static_cast<std::size_t>(i)]; };
  // Block i of Qbar weighs dz_{i+1}, the state at the start of stage i + 1.
  for (int i = 0; i < hp; ++i) Qbar.block(i * nx, i * nx, nx, nx) = (i == hp - 1) ? P : MatrixXd(weight(i + 1) * Q);
  MatrixXd Rbar = MatrixXd::Zero(hp * nu, hp * nu);
  for (int i = 0; i < hp; ++i) Rbar.block(i * nu, i * nu, nu, nu) = weight(i) * R;
  out.H = 2 * (out.Gamma.transpose() * Qbar * out.Gamma + out.M.transpose() * Rbar * out.M);
  out.f = 2 * (out.Gamma.transpose() * Qbar * out.free + out.M.transpose() * Rbar * out.offset);
  out.constant = out.free.dot(Qbar * out.free) + out.offset.dot(Rbar * out.offset);
  return out;
}

MatrixXd riccati_terminal_weight(const Stage& last, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& P,
                                 int stages, double w) {
  MatrixXd X = P;
  for (int t = 0; t < stages; ++t) {
    const MatrixXd BtXA = last.B.transpose() * X * last.A;
    const MatrixXd S = w * R + last.B.transpose() * X * last.B;
    X = w * Q + last.A.transpose() * X * last.A - BtXA.transpose() * S.inverse() * BtXA;
  }
  return X;
}

}  // namespace dense_reference
