#include "mpcbench/method_replay.h"

#include <cstdio>
#include <sstream>

// (The header's literal bars are escaped, as \|, so that markdown keeps the columns.)

namespace mpcbench {

std::string method_rows_markdown(const std::vector<MethodRow>& rows, const std::string& command) {
  std::ostringstream out;
  out << "# " << command << "\n\n"
      << "| Hp | method | variant | steps | not optimal | step median µs | p99 µs | p99/median | max µs | iterations median / max | "
         "warm-start solves | warm active sets median / max | active-set answers | sizeof(Workspace) KiB | max \\|Δu\\| vs condensed | max \\|ΔJ\\|/(1 + \\|J\\|) |\n"
      << "| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  char line[512], warm[64], rounds[64], answers[64];
  for (const auto& r : rows) {
    std::snprintf(warm, sizeof warm, "—");
    std::snprintf(rounds, sizeof rounds, "—");
    std::snprintf(answers, sizeof answers, "—");
    if (r.warm_solves >= 0) {
      std::snprintf(warm, sizeof warm, "%d", r.warm_solves);
      std::snprintf(answers, sizeof answers, "%d", r.active_set_solves);
      std::snprintf(rounds, sizeof rounds, "%.0f / %.0f", r.warm_rounds.median, r.warm_rounds.max);
    }
    std::snprintf(line, sizeof line, "| %d | %s | %s | %d | %d | %.1f | %.1f | %.2f | %.1f | %.0f / %.0f | %s | %s | %s | %.1f | %.1e | %.1e |\n",
                  r.horizon, r.method.c_str(), r.variant.c_str(), r.steps, r.not_optimal, r.step_us.median, r.step_us.p99,
                  r.step_us.p99 / r.step_us.median, r.step_us.max, r.iterations.median, r.iterations.max, warm, rounds, answers,
                  static_cast<double>(r.workspace_bytes) / 1024.0, r.max_input_difference, r.max_objective_difference);
    out << line;
  }
  return out.str();
}

}  // namespace mpcbench
