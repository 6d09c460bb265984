// The condensed MPC problem built the textbook way with dense Eigen matrices (explicit
// products of A_i, O(Hp^3)), from the same A_i, B_i, c_i the solver uses: the independent
// reference for the solver's O(Hp^2) unrolled condensing. The functions are defined in
// dense_reference.cpp: inline, their Eigen expressions cost each including test seconds to compile.
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace dense_reference {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Stage {
  MatrixXd A, B;
  VectorXd c;
};

struct Condensed {
  MatrixXd Gamma;     // stacked dz_1..dz_Hp as Gamma w + free
  VectorXd free;
  VectorXd offset;    // stacked du_0..du_{Hp-1} = M w + offset
  MatrixXd M;
  MatrixXd H;         // over w only (no slacks)
  VectorXd f;
  double constant = 0;
};

// dz0 = x0 - zref_0; held[i] = uref_{min(i, Hc-1)} - uref_i (the hold offset of stage i);
// stage_weight[i] multiplies stage i's Q (i >= 1) and R (empty: all 1), the weights dt_i / Ts of
// a horizon of unequal stages.
Condensed condense(const std::vector<Stage>& stages, const VectorXd& dz0, const MatrixXd& Q,
                    const MatrixXd& R, const MatrixXd& P, int hc, const std::vector<VectorXd>& held,
                    const std::vector<double>& stage_weight = {});

// The textbook Riccati recursion P <- wQ + A'PA - A'PB (wR + B'PB)^-1 B'PA, `stages` times from P
// with the last stage's A and B (cost.terminal_riccati).
MatrixXd riccati_terminal_weight(const Stage& last, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& P,
                                 int stages, double w);

}  // namespace dense_reference
