// Google Benchmark micro-benchmarks of the generated solvers' phases on the QPs of their
// thesis-corner closed loop (recorded once at start-up by mpcbench's recording controller):
//   <variant>/linearize, /condense, /solve_qp_cold, /solve_qp_warm, /step_warm (Traits::solve)
// Every iteration takes the next recorded step, cycling through the run. Only the phase itself is
// timed (manual timing with steady_clock); the preparation (linearize / condense of that step) is
// not. Warm = the recorded order with one workspace carried over, as in the closed loop.
//
//   mpcgen_micro_bench --benchmark_filter=dyn_coupled --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "mpcbench/bench_driver.h"
#include "mpcgen/sim/road/thesis_corner.h"

#if __has_include("kin_lat_hp10.h")
#include "kin_lat_hp10.h"
#endif
#if __has_include("kin_lat_hp25.h")
#include "kin_lat_hp25.h"
#endif
#if __has_include("kin_lat_hp30.h")
#include "kin_lat_hp30.h"
#endif
#if __has_include("kin_coupled_hp25.h")
#include "kin_coupled_hp25.h"
#endif
#if __has_include("dyn_lat_hp25.h")
#include "dyn_lat_hp25.h"
#endif
#if __has_include("dyn_coupled_hp25.h")
#include "dyn_coupled_hp25.h"
#endif

namespace {

using mpcbench::Clock;

const mpcgen::sim::ThesisRun* corner_run(const std::string& variant) {
  for (const auto& run : mpcgen::sim::thesis_runs())
    if (run.variant == variant && run.table != "6.5.1" && run.table != "7.3.1" && run.table != "7.4.1") return &run;
  return nullptr;
}

template <class Traits>
const std::vector<typename Traits::Input>& recorded() {
  static const std::vector<typename Traits::Input> inputs = [] {
    const auto* run = corner_run(Traits::kName);
    if (!run) return std::vector<typename Traits::Input>{};
    return mpcbench::record_closed_loop<Traits>(Traits::kName, *run, mpcgen::sim::make_thesis_corner(), {}, 0.0);
  }();
  return inputs;
}

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

enum class Phase { kLinearize, kCondense, kQpCold, kQpWarm, kStepWarm };

template <class Traits>
void run_phase(benchmark::State& state, Phase phase) {
  const auto& inputs = recorded<Traits>();
  if (inputs.empty()) {
    state.SkipWithError("no recorded QPs");
    return;
  }
  auto ws = std::make_unique<typename Traits::Workspace>();
  Traits::reset(*ws);
  const auto settings = Traits::default_settings();
  typename Traits::Info info{};
  typename Traits::Solution sol{};
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == inputs.size()) {  // the run starts over: so does the warm start
      k = 0;
      Traits::reset(*ws);
    }
    const auto& in = inputs[k++];
    double t = 0;
    switch (phase) {
      case Phase::kLinearize: {
        const auto t0 = Clock::now();
        benchmark::DoNotOptimize(Traits::linearize(in, *ws));
        t = seconds(t0, Clock::now());
        break;
      }
      case Phase::kCondense: {
        Traits::linearize(in, *ws);
        const auto t0 = Clock::now();
        Traits::condense(in, *ws);
        t = seconds(t0, Clock::now());
        break;
      }
      case Phase::kQpCold:
      case Phase::kQpWarm: {
        Traits::linearize(in, *ws);
        Traits::condense(in, *ws);
        if (phase == Phase::kQpCold) Traits::reset(*ws);
        const auto t0 = Clock::now();
        benchmark::DoNotOptimize(Traits::solve_qp(settings, *ws, info));
        t = seconds(t0, Clock::now());
        break;
      }
      case Phase::kStepWarm: {
        const auto t0 = Clock::now();
        benchmark::DoNotOptimize(Traits::solve(in, settings, *ws, sol, info));
        t = seconds(t0, Clock::now());
        break;
      }
    }
    benchmark::ClobberMemory();
    state.SetIterationTime(t);
  }
  state.counters["qps"] = static_cast<double>(inputs.size());
}

template <class Traits>
void register_variant() {
  const std::string name = Traits::kName;
  const struct { const char* label; Phase phase; } phases[] = {
      {"linearize", Phase::kLinearize}, {"condense", Phase::kCondense}, {"solve_qp_cold", Phase::kQpCold},
      {"solve_qp_warm", Phase::kQpWarm}, {"step_warm", Phase::kStepWarm}};
  for (const auto& p : phases) {
    const Phase phase = p.phase;
    benchmark::RegisterBenchmark((name + "/" + p.label).c_str(),
                                 [phase](benchmark::State& s) { run_phase<Traits>(s, phase); })
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
#ifdef MPCGEN_KIN_LAT_HP10_H
  register_variant<kin_lat_hp10::Traits>();
#endif
#ifdef MPCGEN_KIN_LAT_HP25_H
  register_variant<kin_lat_hp25::Traits>();
#endif
#ifdef MPCGEN_KIN_LAT_HP30_H
  register_variant<kin_lat_hp30::Traits>();
#endif
#ifdef MPCGEN_KIN_COUPLED_HP25_H
  register_variant<kin_coupled_hp25::Traits>();
#endif
#ifdef MPCGEN_DYN_LAT_HP25_H
  register_variant<dyn_lat_hp25::Traits>();
#endif
#ifdef MPCGEN_DYN_COUPLED_HP25_H
  register_variant<dyn_coupled_hp25::Traits>();
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
