// Classic fourth-order Runge-Kutta on fixed sub-steps, so a plant's accuracy does not depend on
// the controller's sampling time (a controller must never be judged on its own model error).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace mpcgen::sim {

template <std::size_t N>
using StateVector = std::array<double, N>;

template <std::size_t N, class F>
StateVector<N> rk4_step(const F& f, const StateVector<N>& x, double h) {
  auto axpy = [](const StateVector<N>& a, double s, const StateVector<N>& b) {
    StateVector<N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = a[i] + s * b[i];
    return out;
  };
  const StateVector<N> k1 = f(x);
  const StateVector<N> k2 = f(axpy(x, h / 2, k1));
  const StateVector<N> k3 = f(axpy(x, h / 2, k2));
  const StateVector<N> k4 = f(axpy(x, h, k3));
  StateVector<N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return out;
}

// Integrates over dt with the fewest equal sub-steps no longer than max_substep.
template <std::size_t N, class F>
StateVector<N> rk4_integrate(const F& f, StateVector<N> x, double dt, double max_substep) {
  const int n = std::max(1, static_cast<int>(std::ceil(dt / max_substep - 1e-9)));
  const double h = dt / n;
  for (int i = 0; i < n; ++i) x = rk4_step<N>(f, x, h);
  return x;
}

}  // namespace mpcgen::sim
