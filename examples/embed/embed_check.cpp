// Self-checking test of emitted solvers on a target: solves the inputs of the generated
// embed_cases_<name>.h headers (recorded from the thesis corner closed loop, with the host's
// solutions; see tests/embed/make_cases.cpp) and compares status and u with the host:
//   - double solvers: u within 1e-9 of the host's u, relative per input channel;
//   - float solvers:  u within 1e-4 of the host's double-precision solver's u (and of the host's
//     build of the float solver), relative per input channel with a floor of 1 (SI units).
// One line per case, then "N passed, M failed". Bare metal (Cortex-M under qemu-system-arm):
// output and exit status through semihosting, and solve()'s stack use measured by painting the
// stack. Hosted (EMBED_HOSTED, e.g. aarch64 Linux under qemu-aarch64): stdout and exit code.
//
// Build with -DEMBED_DOUBLE (dyn_coupled_hp25, kin_lat_hp25), -DEMBED_STAGEWISE
// (dyn_coupled_hp100_ipm: the stage-wise QP method at Hp = 100, double) and/or -DEMBED_FLOAT
// (the _float twins); no heap, no exceptions, no RTTI.
#include <cmath>
#include <cstdint>

#ifdef EMBED_DOUBLE
#include "embed_cases_dyn_coupled_hp25.h"
#include "embed_cases_kin_lat_hp25.h"
#endif
#ifdef EMBED_STAGEWISE
#include "embed_cases_dyn_coupled_hp100_ipm.h"
#endif
#ifdef EMBED_FLOAT
#include "embed_cases_dyn_coupled_hp25_float.h"
#include "embed_cases_kin_lat_hp25_float.h"
#endif

#ifdef EMBED_HOSTED
#include <cstdio>
namespace out {
struct Line {
  char buf[200];
  int n = 0;
  Line& operator<<(const char* s) {
    n += std::snprintf(buf + n, sizeof buf - static_cast<unsigned>(n), "%s", s);
    return *this;
  }
  Line& operator<<(int v) {
    n += std::snprintf(buf + n, sizeof buf - static_cast<unsigned>(n), "%d", v);
    return *this;
  }
  Line& sci(double v) {
    n += std::snprintf(buf + n, sizeof buf - static_cast<unsigned>(n), "%.2e", v);
    return *this;
  }
  void line() {
    std::puts(buf);
    n = 0;
    buf[0] = 0;
  }
};
}  // namespace out
#else
#include "semihosting.h"
namespace out {
using Line = semihosting::Line;
}
extern "C" std::uint32_t __stack_limit[];
#endif

namespace {

int g_passed = 0, g_failed = 0;

// max over channels j of max_i |u_ij - r_ij| / max(max_i |r_ij|, floor)
template <class Su, class Sr, int Hp, int Nu>
double relative_u_error(const Su (&u)[Hp][Nu], const Sr (&r)[Hp][Nu], double floor) {
  double worst = 0;
  for (int j = 0; j < Nu; ++j) {
    double err = 0, scale = floor;
    for (int i = 0; i < Hp; ++i) {
      const double ref = static_cast<double>(r[i][j]);
      const double d = std::fabs(static_cast<double>(u[i][j]) - ref);
      if (!(d <= err)) err = d;  // NaN propagates
      if (std::fabs(ref) > scale) scale = std::fabs(ref);
    }
    const double e = err / scale;
    if (!(e <= worst)) worst = e;
  }
  return worst;
}

constexpr std::uint32_t kPaint = 0xC5A1AB1Eu;

// Runs solve() and returns the bytes of stack it used (bare metal; 0 when hosted).
template <class T>
__attribute__((noinline)) int solve_measured(const typename T::Input& in, typename T::Workspace& ws,
                                             typename T::Solution& sol, typename T::Info& info,
                                             typename T::Status& status) {
#ifdef EMBED_HOSTED
  status = T::solve(in, T::default_settings(), ws, sol, info);
  return 0;
#else
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  volatile std::uint32_t* p = __stack_limit;
  std::uint32_t* const top = sp - 16;  // leave this frame alone
  while (p < top) *p++ = kPaint;
  status = T::solve(in, T::default_settings(), ws, sol, info);
  p = __stack_limit;
  while (p < top && *p == kPaint) ++p;
  return static_cast<int>(reinterpret_cast<std::uintptr_t>(sp) - reinterpret_cast<std::uintptr_t>(p));
#endif
}

template <class T, int N>
void run(const char* name, const typename T::Input (&inputs)[N],
         const typename T::Scalar (&host_u)[N][T::kHorizon][T::kNumInputs],
         const double (&host_double_u)[N][T::kHorizon][T::kNumInputs], const int (&host_status)[N]) {
  constexpr bool single = sizeof(typename T::Scalar) == 4;
  const double tolerance = single ? 1e-4 : 1e-9;
  const double floor = single ? 1.0 : 1e-3;
  static typename T::Workspace ws;
  static typename T::Solution sol;
  static typename T::Info info;
  int max_stack = 0;
  for (int k = 0; k < N; ++k) {
    T::reset(ws);
    typename T::Status status{};
    const int stack = solve_measured<T>(inputs[k], ws, sol, info, status);
    if (stack > max_stack) max_stack = stack;
    const double err_host = relative_u_error(sol.u, host_u[k], floor);
    const double err_double = relative_u_error(sol.u, host_double_u[k], floor);
    const bool ok = static_cast<int>(status) == host_status[k] && err_host <= tolerance && err_double <= tolerance;
    (ok ? g_passed : g_failed) += 1;
    out::Line line;
    line << (ok ? "PASS " : "FAIL ") << name << " case " << k << ": status " << static_cast<int>(status) << " (host "
         << host_status[k] << "), " << info.iterations << " iterations, u error vs host ";
    line.sci(err_host) << ", vs host double ";
    line.sci(err_double) << " (tolerance ";
    line.sci(tolerance) << ")";
    line.line();
  }
#ifndef EMBED_HOSTED
  out::Line line;
  line << "stack " << name << " " << max_stack << " bytes";
  line.line();
#endif
}

#define EMBED_RUN(NAME) \
  run<NAME::Traits>(#NAME, embed_cases_##NAME::kInputs, embed_cases_##NAME::kHostU, \
                    embed_cases_##NAME::kHostDoubleU, embed_cases_##NAME::kHostStatus)

}  // namespace

int main() {
#ifdef EMBED_DOUBLE
  EMBED_RUN(dyn_coupled_hp25);
  EMBED_RUN(kin_lat_hp25);
#endif
#ifdef EMBED_STAGEWISE
  EMBED_RUN(dyn_coupled_hp100_ipm);
#endif
#ifdef EMBED_FLOAT
  EMBED_RUN(dyn_coupled_hp25_float);
  EMBED_RUN(kin_lat_hp25_float);
#endif
  out::Line line;
  line << g_passed << " passed, " << g_failed << " failed";
  line.line();
  return g_failed == 0 && g_passed > 0 ? 0 : 1;
}
