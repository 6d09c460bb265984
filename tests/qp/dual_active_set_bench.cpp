// Benchmark (report only): the emitted dual active-set QP solver vs the Ipopt reference on the
// same random MPC-like QPs (tests/qp/random_qp.h).
//
//   qp_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// BM_DualActiveSetCold: qp_reset before every solve (no warm start).
// BM_DualActiveSetWarm: a drifting sequence of QPs (consecutive MPC problems), warm started.
// BM_Ipopt:             solve_with_ipopt as the tests use it (application setup + Ipopt + polish).
// Counters: iterations / active = mean add+drop steps and active-set size per solve.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "dual_active_set_host.h"
#include "ipopt_qp.h"
#include "random_qp.h"

namespace {

using qp_testing::RefQp;

constexpr int kProblems = 16;

template <int N, int M>
std::vector<RefQp> random_set(std::uint64_t seed) {
  std::vector<RefQp> set;
  qp_testing::RandomQpOptions o;
  o.n = N;
  o.m = M;
  for (int i = 0; i < kProblems; ++i) set.push_back(qp_testing::random_mpc_qp(seed + static_cast<std::uint64_t>(i), o));
  return set;
}

// A drifting sequence: the same H and A, slowly changing f and row bounds.
template <int N, int M>
std::vector<RefQp> drifting_sequence(std::uint64_t seed, int steps) {
  qp_testing::RandomQpOptions o;
  o.n = N;
  o.m = M;
  Eigen::VectorXd xhat;
  RefQp qp = qp_testing::random_mpc_qp(seed, o, &xhat);
  const Eigen::VectorXd f0 = qp.f;
  std::mt19937_64 rng(seed + 1);
  std::vector<RefQp> seq;
  for (int s = 0; s < steps; ++s) {
    qp_testing::drift_step(qp, xhat, f0, rng);
    seq.push_back(qp);
  }
  return seq;
}

template <int N, int M>
struct Fixed {
  std::vector<qp_host::DenseQp<N, M>> qps;
  qp_host::QpWorkspace<N, M> ws;
  qp_host::QpResult<N, M> result;
};

template <int N, int M>
std::unique_ptr<Fixed<N, M>> to_fixed_set(const std::vector<RefQp>& set) {
  auto out = std::make_unique<Fixed<N, M>>();
  out->qps.resize(set.size());
  for (size_t i = 0; i < set.size(); ++i) qp_testing::to_fixed<N, M>(set[i], out->qps[i]);
  qp_host::qp_reset(out->ws);
  return out;
}

template <int N, int M>
void BM_DualActiveSetCold(benchmark::State& state) {
  auto fx = to_fixed_set<N, M>(random_set<N, M>(100 + N));
  const qp_host::QpSettings settings{1e-9, 1000, false, 0};
  size_t k = 0;
  double iterations = 0, active = 0, solves = 0;
  for (auto _ : state) {
    qp_host::qp_reset(fx->ws);
    const auto status = qp_host::qp_solve(fx->qps[k], settings, fx->ws, fx->result);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(fx->result.x[0]);
    iterations += fx->result.iterations;
    active += fx->result.active_count;
    solves += 1;
    k = (k + 1) % fx->qps.size();
  }
  state.counters["iterations"] = iterations / solves;
  state.counters["active"] = active / solves;
}

template <int N, int M>
void BM_DualActiveSetWarm(benchmark::State& state) {
  auto fx = to_fixed_set<N, M>(drifting_sequence<N, M>(200 + N, 64));
  const qp_host::QpSettings settings{1e-9, 1000, true, 0};
  size_t k = 0;
  double iterations = 0, active = 0, solves = 0;
  for (auto _ : state) {
    if (k == 0) qp_host::qp_reset(fx->ws);  // the sequence restarts: first solve is cold
    const auto status = qp_host::qp_solve(fx->qps[k], settings, fx->ws, fx->result);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(fx->result.x[0]);
    iterations += fx->result.iterations;
    active += fx->result.active_count;
    solves += 1;
    k = (k + 1) % fx->qps.size();
  }
  state.counters["iterations"] = iterations / solves;
  state.counters["active"] = active / solves;
}

template <int N, int M>
void BM_DualActiveSetSequenceCold(benchmark::State& state) {  // same sequence, no warm start
  auto fx = to_fixed_set<N, M>(drifting_sequence<N, M>(200 + N, 64));
  const qp_host::QpSettings settings{1e-9, 1000, false, 0};
  size_t k = 0;
  double iterations = 0, solves = 0;
  for (auto _ : state) {
    const auto status = qp_host::qp_solve(fx->qps[k], settings, fx->ws, fx->result);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(fx->result.x[0]);
    iterations += fx->result.iterations;
    solves += 1;
    k = (k + 1) % fx->qps.size();
  }
  state.counters["iterations"] = iterations / solves;
}

template <int N, int M>
void BM_Ipopt(benchmark::State& state) {
  const auto set = random_set<N, M>(100 + N);
  size_t k = 0;
  double iterations = 0, solves = 0;
  for (auto _ : state) {
    const auto r = mpcgen::reference::solve_with_ipopt(set[k], 1e-12);
    benchmark::DoNotOptimize(r.x.data());
    iterations += r.ipopt_iterations;
    solves += 1;
    k = (k + 1) % set.size();
  }
  state.counters["ipopt_iterations"] = iterations / solves;
}

}  // namespace

BENCHMARK_TEMPLATE(BM_DualActiveSetCold, 10, 24)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_DualActiveSetCold, 25, 60)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_DualActiveSetCold, 50, 120)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_DualActiveSetSequenceCold, 25, 60)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_DualActiveSetWarm, 25, 60)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_DualActiveSetSequenceCold, 50, 120)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_DualActiveSetWarm, 50, 120)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_Ipopt, 10, 24)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_Ipopt, 25, 60)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_Ipopt, 50, 120)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
