// A sweep handed to a job runner instead of run here: one command line per job for GNU parallel,
// and a Slurm array script whose task K runs job K. Every job writes RESULTS/job-K.json; our code
// schedules nothing.
#pragma once

#include <cstddef>
#include <string>

#include "mpcgen/sim/sweep/sweep_spec.h"

namespace mpcgen::sim::sweep {

struct ScriptPaths {
  std::string mpcsim;       // the program every job runs (absolute: the job runner's cwd may differ)
  std::string spec_file;    // absolute
  std::string results_dir;  // absolute
};

// 'text' in single quotes where the shell would otherwise split or expand it.
std::string shell_quoted(const std::string& text);

// `mpcsim sweep SPEC --job K --results-dir DIR`
std::string job_command(const ScriptPaths& paths, std::size_t job);

// One job_command per line, jobs in order: `parallel --joblog LOG --resume < FILE` runs them.
std::string parallel_job_list(const SweepSpec& spec, const ScriptPaths& paths);

// `sbatch FILE` submits the array 0..N-1; task K runs job K. Throws std::invalid_argument if the
// results folder has whitespace (an #SBATCH line cannot hold it).
std::string slurm_array_script(const SweepSpec& spec, const ScriptPaths& paths);

}  // namespace mpcgen::sim::sweep
