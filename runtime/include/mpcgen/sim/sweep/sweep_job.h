// Running a sweep's jobs: one closed loop per job, reported as one JSON line (its settings, then
// its indicators). A failed closed loop (left the road, unfinished, ...) is a result: its line
// says "failure": true. A job that throws is an error: it has no line.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/sweep/sweep_spec.h"
#include "mpcgen/sim/control/variant_registry.h"

namespace mpcgen::sim::sweep {

// The road, the car (plant, references and speed profile alike, as mpcsim --vehicle) and the
// scenario a single mpcsim command line with these settings drives (without the log: every
// figure of a job comes from its indicators). Shared with the tuner.
CornerGeometry job_corner(const RunSettings& settings);  // when the road is "corner"
Path job_road(const RunSettings& settings);
VehicleParams job_vehicle(const RunSettings& settings);
Scenario job_scenario(const RunSettings& settings, const VehicleParams& params);

// The job's line, without the trailing newline. Throws what the closed loop throws.
std::string run_job_line(const SweepSpec& spec, std::size_t job, const VariantRegistry& registry);

struct LocalRunResult {
  std::vector<std::string> lines;   // per job; empty where the job threw
  std::vector<std::string> errors;  // "job K: WHAT", in job order
};

// Every job on `threads` workers (0: one per core), each taking the next job; the lines come back
// in job order whatever the scheduling. `on_done(done, total)` is called after each job (from the
// workers, serialised).
LocalRunResult run_jobs_locally(const SweepSpec& spec, const VariantRegistry& registry, unsigned threads,
                                const std::function<void(std::size_t, std::size_t)>& on_done = {});

// DIR/job-K.json with K zero-padded to the width of the largest job number (so the files sort
// in job order).
std::string job_result_file(const std::string& results_dir, std::size_t job, std::size_t jobs);

// Writes `text` to FILE.tmp.PID then renames it to FILE, so a reader never sees half a file and
// a crashed writer leaves no FILE. Throws std::runtime_error naming the file.
void write_file_atomically(const std::string& file, const std::string& text);

}  // namespace mpcgen::sim::sweep
