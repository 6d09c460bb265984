#include "tune_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "mpcgen/sim/cli/flag_checks.h"
#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/report/line_plot.h"
#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/sweep/sweep_job.h"
#include "mpcgen/sim/tune/tuner.h"

namespace fs = std::filesystem;
using namespace mpcgen::sim;
using namespace mpcgen::sim::tune;
using mpcgen::sim::cli::non_empty;

namespace {

std::string weights_text(const TuneSpec& spec, const std::vector<double>& weights) {
  std::string out;
  for (std::size_t i = 0; i < weights.size(); ++i)
    out += (i ? " " : "") + spec.tuned[i].name + "=" + number_text("%.4g", weights[i]);
  return out;
}

std::string evaluation_text(const Evaluation& e) {
  char line[160];
  std::snprintf(line, sizeof line, "%d/%d failed, zmax %.2f cm, dz %.2f cm, udev %.3f deg, objective %.6g", e.failures,
                e.runs, e.zmax_cm, e.dz_cm, e.udev_deg, e.objective);
  return line;
}

}  // namespace

int tune_command(int argc, char** argv, const std::string& command) {
  CLI::App app{"Tune the run-time weights of a generated solver on closed loops over a scenario set (a YAML "
               "spec) with NLopt's derivative-free algorithms; write the tuned weights (for mpcsim --weights), "
               "the search history as CSV and its plot.",
               "mpcsim tune"};
  std::string spec_file, output_dir = ".";
  unsigned threads = 0;
  app.add_option("spec", spec_file, "the tuning spec (YAML; docs/simulator.md \"Tuning\")")
      ->required()
      ->check(non_empty("a file name"));
  app.add_option("-o,--output-dir", output_dir,
                 "write NAME.weights.yaml, NAME.history.csv and NAME.history.png here (NAME: the spec's name)")
      ->capture_default_str()
      ->check(non_empty("a folder name"));
  app.add_option("-j,--threads", threads, "run each evaluation's scenarios on this many threads (default: one per core)")
      ->check(CLI::Range(1u, 4096u));
  try {
    app.parse(argc, argv);
    if (fs::exists(output_dir) && !fs::is_directory(output_dir))
      throw CLI::ValidationError("--output-dir", "'" + output_dir + "' exists and is not a directory");
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }

  try {
    const auto start = std::chrono::steady_clock::now();
    const VariantRegistry& registry = generated_variants();
    const TuneSpec spec = load_tune_spec(spec_file, registry);
    const unsigned workers = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    const bool tty = ::isatty(STDERR_FILENO);
    const TuneResult result = run_tuning(spec, registry, workers, [&](const Evaluation& e, const Evaluation& best) {
      if (tty)
        std::cerr << "mpcsim tune: " << e.index << " " << e.phase << ": " << evaluation_text(e) << " (best "
                  << number_text("%.6g", best.objective) << ")\n";
    });

    fs::create_directories(output_dir);
    const std::string stem = (fs::path(output_dir) / spec.name).string();
    const Evaluation& first = result.history.front();
    const Evaluation& best = result.history[result.best];
    const std::vector<std::string> header{
        "Tuned by: " + command,
        spec.variant + " on " + std::to_string(spec.scenarios.jobs.size()) + " scenarios of " + spec.file + ", " +
            std::to_string(result.history.size()) + " evaluations, seed " + std::to_string(spec.seed),
        "start: " + evaluation_text(first), "tuned: " + evaluation_text(best),
        "Rerun one scenario with: mpcsim --weights " + stem + ".weights.yaml ..."};
    sweep::write_file_atomically(stem + ".weights.yaml", weights_file_text(tuned_weights(spec, result), header));
    sweep::write_file_atomically(stem + ".history.csv", history_csv(spec, result));
    write_plot_png(stem + ".history.png", history_plot(spec, result));  // (temporary, then renamed)

    for (const std::string& note : result.notes) std::cout << "mpcsim tune: " << note << "\n";
    std::cout << "mpcsim tune: start " << weights_text(spec, first.weights) << ": " << evaluation_text(first) << "\n";
    std::cout << "mpcsim tune: tuned " << weights_text(spec, best.weights) << ": " << evaluation_text(best) << "\n";
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "mpcsim tune: " << result.history.size() << " evaluations of " << spec.scenarios.jobs.size()
              << " scenarios in " << number_text("%.1f", seconds) << " s; wrote " << stem << ".weights.yaml, " << stem
              << ".history.csv, " << stem << ".history.png\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "mpcsim tune: " << e.what() << "\n";
    return 1;
  }
}
