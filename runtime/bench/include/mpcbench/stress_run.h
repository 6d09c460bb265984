// mpcbench --stress N: N instances of mpcbench/stress.h, spread round-robin over the solvers of
// this build (each at its own n, m and row spans) and the five categories, solved cold with the
// solver's default settings and judged against the answer the instance was built with.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mpcbench/bench_driver.h"
#include "mpcbench/stress.h"

namespace mpcbench {

struct StressOptions {
  long long count = 0;      // instances in total
  std::uint64_t seed = 1;   // instance i uses the seed mixed from (seed, i)
  std::string failures_dir; // non-empty: every wrong answer's QP as DIR/<variant>_<i>.txt (docs/qp-format.md)
};

struct StressVariantCounts {
  std::string variant;
  int n = 0, m = 0;
  long long solved = 0, agrees = 0, wrong = 0, max_iterations = 0, numerical_failure = 0, other = 0;
};

struct StressReport {
  long long count = 0;
  std::uint64_t seed = 0;
  std::array<std::array<long long, kNumStressOutcomes>, kNumStressCategories> counts{};
  long long invalid_instances = 0;  // the construction's own certificate failed (a bug of the generator)
  std::vector<StressVariantCounts> variants;
  std::vector<std::string> wrong_cases;  // "variant #i category: ..." for the first wrong answers
  double seconds = 0;
  long long wrong() const;
};

// Throws std::runtime_error if a failing QP cannot be written.
StressReport run_stress(const std::vector<VariantBench*>& solvers, const StressOptions& options);

// The seed of instance i of a run with --seed `seed` (make_stress_instance): a case the run lists
// ("dyn_coupled_hp25_float #671") can be rebuilt on its own.
std::uint64_t stress_instance_seed(std::uint64_t seed, long long i);

std::string stress_markdown(const StressReport& report);

}  // namespace mpcbench
