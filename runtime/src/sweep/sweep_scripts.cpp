#include "mpcgen/sim/sweep/sweep_scripts.h"

#include <sstream>
#include <stdexcept>

namespace mpcgen::sim::sweep {

std::string shell_quoted(const std::string& text) {
  if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%") ==
                           std::string::npos)
    return text;
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

namespace {

std::string command_prefix(const ScriptPaths& p) {
  return shell_quoted(p.mpcsim) + " sweep " + shell_quoted(p.spec_file);
}

}  // namespace

std::string job_command(const ScriptPaths& paths, std::size_t job) {
  return command_prefix(paths) + " --job " + std::to_string(job) + " --results-dir " + shell_quoted(paths.results_dir);
}

std::string parallel_job_list(const SweepSpec& spec, const ScriptPaths& paths) {
  std::string out;
  for (std::size_t k = 0; k < spec.jobs.size(); ++k) out += job_command(paths, k) + "\n";
  return out;
}

std::string slurm_array_script(const SweepSpec& spec, const ScriptPaths& paths) {
  if (paths.results_dir.find_first_of(" \t\n'\"") != std::string::npos)
    throw std::invalid_argument("the results folder '" + paths.results_dir +
                                "' has whitespace or quotes: an #SBATCH --output line cannot hold it");
  const std::size_t n = spec.jobs.size();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Slurm array of sweep " << spec.name << ": " << n << " jobs of " << paths.spec_file << ".\n"
    << "# Submit with `sbatch THIS_FILE` (options given to sbatch override the lines below); task K\n"
    << "# writes " << paths.results_dir << "/job-K.json; then `mpcsim merge " << paths.results_dir
    << "/job-*.json` checks that every job wrote its line and makes the tables.\n"
    << "#SBATCH --job-name=" << spec.name << "\n"
    << "#SBATCH --array=0-" << n - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << paths.results_dir << "/slurm-%A_%a.out\n"
    << "set -euo pipefail\n"
    << "exec " << command_prefix(paths) << " --job \"$SLURM_ARRAY_TASK_ID\" --results-dir "
    << shell_quoted(paths.results_dir) << "\n";
  return s.str();
}

}  // namespace mpcgen::sim::sweep
