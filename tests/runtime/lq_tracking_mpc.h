// A small unconstrained tracking MPC of the kinematic model in the generated solvers' Traits shape
// (Euler discretisation linearised at zref_i, uref_i as thesis 5.6.4, condensed and solved with
// Eigen). Not a generated solver: it checks that the harness's references let a real MPC track
// the corner the way the thesis reports, before the generated solvers exist.
#pragma once

#include <Eigen/Dense>
#include <cmath>

namespace lq {

enum class Status : int { kOptimal = 0 };
inline const char* to_string(Status) { return "optimal"; }

template <int Hp>
struct KinLat {
  using Scalar = double;
  static constexpr int kNumStates = 4, kNumInputs = 1, kNumParameters = 1, kParameterSlots = 1;
  static constexpr int kHorizon = Hp;
  static constexpr Scalar kSamplingTime = 0.01;
  static constexpr const char* kStateNames[] = {"X", "Y", "psi", "v"};
  static constexpr const char* kInputNames[] = {"delta"};
  static constexpr const char* kParameterNames[] = {"a"};
  using Status = lq::Status;
  static constexpr double kWheelbase = 2.807;

  struct Input {
    Scalar x0[4];
    Scalar zref[Hp + 1][4];
    Scalar uref[Hp][1];
    Scalar u_prev[1];
    Scalar param[Hp][1];
  };
  struct Settings { Scalar tolerance; int max_iterations; bool warm_start; };
  struct Solution { Scalar u[Hp][1]; Scalar z[Hp + 1][4]; };
  struct Info { int iterations; int active_constraints; Scalar objective; Scalar primal_residual; Scalar dual_residual; };
  struct Workspace {};

  static Settings default_settings() { return {1e-9, 1, false}; }
  static void reset(Workspace&) {}

  // Table 7.1.1 weights: Q = [100, 100, 1, 0], R = 10, P = [500, 500, 5, 0].
  static Status solve(const Input& in, const Settings&, Workspace&, Solution& sol, Info& info) {
    using Mat = Eigen::Matrix<double, 4 * Hp, Hp>;
    const double ts = kSamplingTime, L = kWheelbase;
    Mat gamma = Mat::Zero();
    Eigen::Matrix<double, 4 * Hp, 1> free_response;
    Eigen::Vector4d e(in.x0[0] - in.zref[0][0], in.x0[1] - in.zref[0][1], in.x0[2] - in.zref[0][2],
                      in.x0[3] - in.zref[0][3]);
    Eigen::Matrix<double, 4, Hp> reach = Eigen::Matrix<double, 4, Hp>::Zero();  // effect of u_j on e_i
    for (int i = 0; i < Hp; ++i) {
      const double psi = in.zref[i][2], v = in.zref[i][3], d = in.uref[i][0], a = in.param[i][0];
      Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
      A(0, 2) = -ts * v * std::sin(psi);
      A(0, 3) = ts * std::cos(psi);
      A(1, 2) = ts * v * std::cos(psi);
      A(1, 3) = ts * std::sin(psi);
      A(2, 3) = ts * std::tan(d) / L;
      Eigen::Vector4d B(0, 0, ts * v / (L * std::cos(d) * std::cos(d)), 0);
      // Offset: where the reference itself goes under the model, minus the next reference.
      Eigen::Vector4d c(in.zref[i][0] + ts * v * std::cos(psi) - in.zref[i + 1][0],
                        in.zref[i][1] + ts * v * std::sin(psi) - in.zref[i + 1][1],
                        in.zref[i][2] + ts * v * std::tan(d) / L - in.zref[i + 1][2],
                        in.zref[i][3] + ts * a - in.zref[i + 1][3]);
      e = A * e + c;
      reach = A * reach;
      reach.col(i) = B;
      free_response.template segment<4>(4 * i) = e;
      gamma.template block<4, Hp>(4 * i, 0) = reach;
    }
    Eigen::Matrix<double, 4 * Hp, 1> q;
    for (int i = 0; i < Hp; ++i) {
      const bool last = i == Hp - 1;
      q.template segment<4>(4 * i) = last ? Eigen::Vector4d(500, 500, 5, 0) : Eigen::Vector4d(100, 100, 1, 0);
    }
    const Eigen::Matrix<double, Hp, Hp> H =
        gamma.transpose() * q.asDiagonal() * gamma + 10.0 * Eigen::Matrix<double, Hp, Hp>::Identity();
    const Eigen::Matrix<double, Hp, 1> g = gamma.transpose() * q.asDiagonal() * free_response;
    const Eigen::Matrix<double, Hp, 1> du = H.ldlt().solve(-g);
    for (int i = 0; i < Hp; ++i) sol.u[i][0] = in.uref[i][0] + du(i);
    info = {1, 0, 0.0, 0.0, 0.0};
    return Status::kOptimal;
  }
};

}  // namespace lq
