// mpcbench --stress (mpcbench/stress_run.h, docs/stress.md).
#include "mpcbench/stress_run.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace mpcbench {

std::uint64_t stress_instance_seed(std::uint64_t seed, long long i) {
  std::uint64_t h = seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(i) + 1;
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDULL;
  h ^= h >> 33;
  return h;
}

namespace {

constexpr std::size_t kMaxListedCases = 20;

}  // namespace

long long StressReport::wrong() const {
  long long w = invalid_instances;
  for (const auto& row : counts)
    w += row[static_cast<int>(StressOutcome::kWrongOptimal)] + row[static_cast<int>(StressOutcome::kWrongInfeasible)];
  return w;
}

StressReport run_stress(const std::vector<VariantBench*>& solvers, const StressOptions& options) {
  StressReport rep;
  rep.count = options.count;
  rep.seed = options.seed;
  for (const auto* s : solvers) {
    StressVariantCounts c;
    c.variant = s->name();
    c.n = s->num_variables();
    c.m = s->num_constraints();
    rep.variants.push_back(c);
  }
  if (!options.failures_dir.empty()) std::filesystem::create_directories(options.failures_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const long long V = static_cast<long long>(solvers.size());
  for (long long i = 0; i < options.count && V > 0; ++i) {
    VariantBench& solver = *solvers[static_cast<std::size_t>(i % V)];
    StressVariantCounts& vc = rep.variants[static_cast<std::size_t>(i % V)];
    const auto category = static_cast<StressCategory>((i / V) % kNumStressCategories);
    const StressInstance inst =
        make_stress_instance(category, solver.num_variables(), solver.row_spans(), stress_instance_seed(options.seed, i),
                             solver.single_precision());
    const std::string bad = check_certificate(inst);
    if (!bad.empty()) {
      ++rep.invalid_instances;
      if (rep.wrong_cases.size() < kMaxListedCases)
        rep.wrong_cases.push_back(solver.name() + " #" + std::to_string(i) + " " + category_name(category) +
                                  ": invalid instance: " + bad);
      continue;
    }
    const SolveQpReport r = solver.solve(inst.qp, 1);
    const StressVerdict v = judge(inst, r.status, r.x, stress_tolerances(solver.single_precision()));
    ++rep.counts[static_cast<int>(category)][static_cast<int>(v.outcome)];
    ++vc.solved;
    switch (v.outcome) {
      case StressOutcome::kAgrees: ++vc.agrees; break;
      case StressOutcome::kWrongOptimal:
      case StressOutcome::kWrongInfeasible: ++vc.wrong; break;
      case StressOutcome::kMaxIterations: ++vc.max_iterations; break;
      case StressOutcome::kNumericalFailure: ++vc.numerical_failure; break;
      case StressOutcome::kOtherStatus: ++vc.other; break;
    }
    if (v.outcome == StressOutcome::kWrongOptimal || v.outcome == StressOutcome::kWrongInfeasible) {
      std::string file;
      if (!options.failures_dir.empty()) {
        file = options.failures_dir + "/" + solver.name() + "_" + std::to_string(i) + ".txt";
        write_qp_file(file, inst.qp);
      }
      if (rep.wrong_cases.size() < kMaxListedCases) {
        char detail[160];
        std::snprintf(detail, sizeof detail, ": %s (violation %.3g, objective error %.3g)", outcome_name(v.outcome),
                      v.violation, v.objective_error);
        rep.wrong_cases.push_back(solver.name() + " #" + std::to_string(i) + " " + category_name(category) + detail +
                                  (file.empty() ? "" : " " + file));
      }
    }
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

std::string stress_markdown(const StressReport& rep) {
  std::ostringstream out;
  out << "| category |";
  for (int o = 0; o < kNumStressOutcomes; ++o) out << " " << outcome_name(static_cast<StressOutcome>(o)) << " |";
  out << " total |\n| --- |";
  for (int o = 0; o <= kNumStressOutcomes; ++o) out << " ---: |";
  out << "\n";
  std::array<long long, kNumStressOutcomes> column{};
  long long all = 0;
  for (int c = 0; c < kNumStressCategories; ++c) {
    long long total = 0;
    out << "| " << category_name(static_cast<StressCategory>(c)) << " |";
    for (int o = 0; o < kNumStressOutcomes; ++o) {
      out << " " << rep.counts[c][o] << " |";
      total += rep.counts[c][o];
      column[o] += rep.counts[c][o];
    }
    all += total;
    out << " " << total << " |\n";
  }
  out << "| **all** |";
  for (long long v : column) out << " " << v << " |";
  out << " " << all << " |\n\n";
  out << "| solver | n | m | QPs | agrees | wrong | max iterations | numerical failure | other |\n"
         "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const auto& v : rep.variants)
    out << "| " << v.variant << " | " << v.n << " | " << v.m << " | " << v.solved << " | " << v.agrees << " | "
        << v.wrong << " | " << v.max_iterations << " | " << v.numerical_failure << " | " << v.other << " |\n";
  out << "\n";
  if (rep.invalid_instances > 0) out << "invalid instances (construction certificate failed): " << rep.invalid_instances << "\n\n";
  char line[128];
  std::snprintf(line, sizeof line, "%lld QPs, seed %llu, %.1f s, %lld wrong\n", rep.count,
                static_cast<unsigned long long>(rep.seed), rep.seconds, rep.wrong());
  out << line;
  for (const auto& w : rep.wrong_cases) out << "- " << w << "\n";
  return out.str();
}

}  // namespace mpcbench
