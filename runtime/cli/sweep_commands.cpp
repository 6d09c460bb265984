#include "sweep_commands.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "mpcgen/sim/sweep/sweep_job.h"
#include "mpcgen/sim/sweep/sweep_merge.h"
#include "mpcgen/sim/sweep/sweep_plot.h"
#include "mpcgen/sim/sweep/sweep_scripts.h"
#include "mpcgen/sim/sweep/sweep_spec.h"
#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/cli/flag_checks.h"

namespace fs = std::filesystem;
using namespace mpcgen::sim;
using namespace mpcgen::sim::sweep;
using mpcgen::sim::cli::non_empty;

namespace {

// The running program, so the job list and the Slurm script call this very build.
std::string this_program(const char* argv0) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::absolute(argv0).lexically_normal().string() : self.string();
}

std::string absolute_path(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

void make_parent_folder(const std::string& file) {
  const fs::path dir = fs::absolute(file).parent_path();
  if (!dir.empty()) fs::create_directories(dir);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int sweep_command(int argc, char** argv, const std::string& command) {
  (void)command;
  CLI::App app{"Run a sweep of closed loops (a grid and/or a list, from a YAML spec): here on every core, one "
               "job at a time (--job), or as a GNU parallel job list and a Slurm array script.",
               "mpcsim sweep"};
  std::string spec_file, output, results_dir, parallel_jobs, slurm_script;
  unsigned threads = 0;
  std::size_t job = 0;
  bool count = false;
  app.add_option("spec", spec_file, "the sweep spec (YAML; docs/simulator.md \"Sweeps\")")
      ->required()
      ->check(non_empty("a file name"));
  auto* output_opt = app.add_option("-o,--output", output,
                                    "write the job lines here (all jobs: one line each in job order; with --job: "
                                    "that job's line) instead of to standard output")
                         ->check(non_empty("a file name"));
  auto* threads_opt = app.add_option("-j,--threads", threads, "run the jobs on this many threads (default: one per core)")
                          ->check(CLI::Range(1u, 4096u));
  // (checked as text: converted to size_t, "-1" became job 2^64 - 1)
  const CLI::Validator job_number(
      [](std::string& text) { return text.rfind('-', 0) == 0 ? "'" + text + "' is not a job number (0, 1, 2, ...)" : ""; },
      "");
  auto* job_opt = app.add_option("--job", job, "run only job K (0-based; what one GNU parallel line or Slurm array task runs)")
                      ->check(job_number);
  auto* dir_opt = app.add_option("--results-dir", results_dir,
                                 "with --job: write the line to DIR/job-K.json; with --parallel-jobs/--slurm-script: "
                                 "the folder every job writes to")
                      ->check(non_empty("a folder name"));
  auto* parallel_opt = app.add_option("--parallel-jobs", parallel_jobs,
                                      "write one command per job here for GNU parallel, and run nothing")
                           ->check(non_empty("a file name"));
  auto* slurm_opt = app.add_option("--slurm-script", slurm_script,
                                   "write a Slurm array script here (task K runs job K), and run nothing")
                        ->check(non_empty("a file name"));
  auto* count_opt = app.add_flag("--count", count, "print the number of jobs and run nothing");
  job_opt->excludes(threads_opt)->excludes(parallel_opt)->excludes(slurm_opt)->excludes(count_opt);
  output_opt->excludes(dir_opt)->excludes(parallel_opt)->excludes(slurm_opt)->excludes(count_opt);
  threads_opt->excludes(parallel_opt)->excludes(slurm_opt)->excludes(count_opt);
  parallel_opt->needs(dir_opt);
  slurm_opt->needs(dir_opt);
  try {
    app.parse(argc, argv);
    if (*dir_opt && !*job_opt && !*parallel_opt && !*slurm_opt)
      throw CLI::ValidationError("--results-dir", "goes with --job, --parallel-jobs or --slurm-script");
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }

  try {
    const VariantRegistry& registry = generated_variants();
    const SweepSpec spec = load_sweep_spec(spec_file, registry);
    const std::size_t n = spec.jobs.size();
    if (count) {
      std::cout << n << "\n";
      return 0;
    }
    if (*job_opt) {
      if (job >= n)
        throw std::invalid_argument("--job: " + std::to_string(job) + " is not a job of " + spec_file + " (it has " +
                                    std::to_string(n) + ": 0-" + std::to_string(n - 1) + ")");
      const std::string line = run_job_line(spec, job, registry) + "\n";
      if (*dir_opt) {
        fs::create_directories(results_dir);
        write_file_atomically(job_result_file(results_dir, job, n), line);
      } else if (*output_opt) {
        make_parent_folder(output);
        write_file_atomically(output, line);
      } else {
        std::cout << line;
      }
      return 0;
    }
    if (*parallel_opt || *slurm_opt) {
      const ScriptPaths paths{this_program(argv[0]), absolute_path(spec_file), absolute_path(results_dir)};
      fs::create_directories(paths.results_dir);  // Slurm opens its --output files there before the job starts
      if (*parallel_opt) {
        make_parent_folder(parallel_jobs);
        write_file_atomically(parallel_jobs, parallel_job_list(spec, paths));
        std::cerr << "mpcsim sweep: " << n << " job commands in " << parallel_jobs << "\n";
      }
      if (*slurm_opt) {
        make_parent_folder(slurm_script);
        write_file_atomically(slurm_script, slurm_array_script(spec, paths));
        fs::permissions(slurm_script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
        std::cerr << "mpcsim sweep: Slurm array 0-" << n - 1 << " in " << slurm_script << "\n";
      }
      return 0;
    }

    const auto start = std::chrono::steady_clock::now();
    const unsigned workers = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    const bool tty = ::isatty(STDERR_FILENO);
    const LocalRunResult result = run_jobs_locally(spec, registry, workers, [&](std::size_t done, std::size_t total) {
      if (tty) std::cerr << "\rmpcsim sweep: " << done << "/" << total << " jobs" << std::flush;
    });
    if (tty) std::cerr << "\n";
    std::string text;
    int ok = 0, ran = 0;
    for (const std::string& line : result.lines) {
      if (line.empty()) continue;
      text += line + "\n";
      ++ran;
      ok += nlohmann::json::parse(line)["failure"].get<bool>() ? 0 : 1;
    }
    if (*output_opt) {
      make_parent_folder(output);
      write_file_atomically(output, text);
    } else {
      std::cout << text << std::flush;
    }
    for (const std::string& e : result.errors) std::cerr << "mpcsim sweep: " << e << "\n";
    char summary[256];
    std::snprintf(summary, sizeof summary,
                  "mpcsim sweep: %zu jobs on %u threads: %d ran (%d ok, %d failed closed loops), %zu errors (%.1f s)\n",
                  n, workers, ran, ok, ran - ok, result.errors.size(), seconds_since(start));
    std::cerr << summary;
    return result.errors.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "mpcsim sweep: " << e.what() << "\n";
    return 1;
  }
}

int merge_command(int argc, char** argv, const std::string& command) {
  CLI::App app{"Gather the job lines of mpcsim sweep into one table grouped by chosen keys (completion counts, "
               "medians of zmax, dz, udev and solve time), and optionally plot one indicator against a swept key.",
               "mpcsim merge"};
  std::vector<std::string> files, by;
  std::string markdown, csv, plot_file;
  SweepPlotRequest plot_request;
  bool allow_missing = false;
  app.add_option("lines", files, "files of job lines (the --output of a local sweep, or the job-K.json files)")
      ->required()
      ->check(CLI::ExistingFile);  // (an empty name is not an existing file)
  app.add_option("--by", by,
                 "group by these fields, comma-separated (default: the run keys that differ between the lines); "
                 "with --plot: one series per combination of their values, --x left out")
      ->delimiter(',');
  app.add_option("--markdown", markdown, "write the table as Markdown here")->check(non_empty("a file name"));
  app.add_option("--csv", csv, "write the table as CSV here")->check(non_empty("a file name"));
  auto* plot_opt = app.add_option("--plot", plot_file,
                                  "plot --y against --x here: PNG, or SVG/PDF when the name ends in .svg/.pdf")
                       ->check(non_empty("a file name"));
  auto* x_opt = app.add_option("--x", plot_request.x, "with --plot: the field on the x axis (a number on every line: speed, offset, ...)")
                    ->check(non_empty("a field name"));
  auto* y_opt = app.add_option("--y", plot_request.y,
                               "with --plot: the indicator on the y axis: a number field (zmax_cm, dz_cm, udev_deg, "
                               "tsol_median_us, ...; median of the runs) or a true/false one (failure, completed, "
                               "left_road; fraction of the runs)")
                    ->check(non_empty("a field name"));
  plot_opt->needs(x_opt)->needs(y_opt);
  x_opt->needs(plot_opt);
  y_opt->needs(plot_opt);
  app.add_flag("--allow-missing", allow_missing, "merge even if some jobs of a sweep wrote no line (they are counted)");
  try {
    app.parse(argc, argv);  // (CLI11 drops the empty items of --by a,,b and rejects --by , as no value)
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    std::vector<LinesFile> inputs;
    for (const std::string& f : files) {
      std::ifstream in(f);
      std::ostringstream text;
      text << in.rdbuf();
      if (!in && !in.eof()) throw MergeError(f, 0, "cannot read");
      inputs.push_back({f, text.str()});
    }
    const MergedTable table = merge_lines(inputs, by, allow_missing);
    const std::string md = merged_markdown(table, command);
    LinePlot plot;
    if (*plot_opt) {  // before any file is written: a bad --x/--y writes nothing
      plot_request.by = table.keys;  // the table's groups: --by, or the keys that vary
      plot = sweep_plot(inputs, plot_request);
    }
    if (!markdown.empty()) {
      make_parent_folder(markdown);
      write_file_atomically(markdown, md);
    }
    if (!csv.empty()) {
      make_parent_folder(csv);
      write_file_atomically(csv, merged_csv(table));
    }
    if (*plot_opt) {
      make_parent_folder(plot_file);
      write_plot(plot_file, plot);
      std::size_t points = 0;
      for (const PlotSeries& s : plot.series) points += s.x.size();
      std::cerr << "mpcsim merge: " << plot_request.y << " against " << plot_request.x << " (" << plot.series.size()
                << " series, " << points << " points) in " << plot_file << "\n";
    }
    std::cout << md;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "mpcsim merge: " << e.what() << "\n";
    return 1;
  }
}
