#include "mpcgen/sim/sweep/sweep_job.h"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "mpcgen/sim/road/centre_line_csv.h"
#include "mpcgen/sim/sweep/indexed_jobs.h"
#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/report/run_log_csv.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/vehicle/vehicle_file.h"

namespace mpcgen::sim::sweep {

CornerGeometry job_corner(const RunSettings& s) {
  CornerGeometry corner;
  corner.transition_length = s.transition;
  corner.radius = s.corner_radius;
  corner.angle_deg = s.corner_angle;
  corner.spacing = s.corner_spacing;
  return corner;
}

Path job_road(const RunSettings& s) {
  return s.road == "corner" ? make_thesis_corner(job_corner(s)) : load_centre_line_csv(s.road_file);
}

VehicleParams job_vehicle(const RunSettings& s) {
  return s.vehicle_file.empty() ? vehicle_preset(s.vehicle) : load_vehicle_yaml(s.vehicle_file);
}

Scenario job_scenario(const RunSettings& s, const VehicleParams& params) {
  Scenario scenario;
  scenario.strategy = parse_strategy(s.strategy);
  scenario.profile = parse_profile_kind(s.profile);
  scenario.kinematic_heading = parse_kinematic_heading(s.kinematic_heading);
  scenario.profile_settings.v_cap = s.speed;
  scenario.profile_settings.constant_speed = s.cruise_speed;
  scenario.profile_settings.mu = s.profile_mu > 0.0 ? s.profile_mu : params.mu;
  scenario.profile_settings.gravity = params.gravity;
  scenario.initial_offset = s.offset;
  scenario.accelerated_stages = s.accelerated_stages;
  scenario.max_time = s.max_time;
  scenario.record_log = false;
  return scenario;
}

std::string run_job_line(const SweepSpec& spec, std::size_t job, const VariantRegistry& registry) {
  if (job >= spec.jobs.size())
    throw std::out_of_range("job " + std::to_string(job) + " does not exist: the sweep has " +
                            std::to_string(spec.jobs.size()) + " jobs (0-" + std::to_string(spec.jobs.size() - 1) + ")");
  const RunSettings& s = spec.jobs[job].settings;
  const VehicleParams params = job_vehicle(s);
  const Path path = job_road(s);
  std::unique_ptr<Controller> controller = registry.create(s.variant);
  std::unique_ptr<Plant> plant = make_plant(parse_plant_kind(s.plant), params);
  const Scenario scenario = job_scenario(s, params);
  const RunResult run = run_closed_loop(path, *plant, *controller, scenario, params);
  const Indicators& i = run.indicators;

  nlohmann::ordered_json line;
  line["sweep"] = spec.name;
  line["job"] = job;
  line["jobs"] = spec.jobs.size();
  line["variant"] = s.variant;
  line["plant"] = s.plant;
  line["road"] = s.road;
  line["strategy"] = s.strategy;
  line["profile"] = s.profile;
  line["kinematic_heading"] = s.kinematic_heading;
  line["speed"] = s.speed;
  line["cruise_speed"] = s.cruise_speed;
  line["profile_mu"] = s.profile_mu;
  line["transition"] = s.transition;
  line["corner_radius"] = s.corner_radius;
  line["corner_angle"] = s.corner_angle;
  line["corner_spacing"] = s.corner_spacing;
  line["vehicle"] = s.vehicle;
  line["offset"] = s.offset;
  line["max_time"] = s.max_time;
  line["accelerated_stages"] = s.accelerated_stages;
  line["result"] = indicator_verdict(i);
  line["failure"] = i.failure();
  line["completed"] = i.completed;
  line["left_road"] = i.left_road;
  line["reentered"] = i.reentered;
  line["steps"] = i.steps;
  line["zmax_cm"] = i.zmax_cm;
  line["dz_cm"] = i.dz_cm;
  line["udev_deg"] = i.udev_deg;
  line["adev"] = i.adev;
  line["vdev"] = i.vdev;
  line["tsol_median_us"] = i.tsol.median_us;
  line["tsol_mean_us"] = i.tsol.mean_us;
  line["tsol_p99_us"] = i.tsol.p99_us;
  line["tsol_max_us"] = i.tsol.max_us;
  line["iterations_mean"] = i.iterations_mean;
  line["iterations_max"] = i.iterations_max;
  line["nonoptimal_steps"] = i.nonoptimal_steps;
  line["max_steering_rate_deg_s"] = i.max_steering_rate_deg_s;
  line["time_s"] = i.time;
  line["distance_m"] = i.distance;
  return line.dump();
}

LocalRunResult run_jobs_locally(const SweepSpec& spec, const VariantRegistry& registry, unsigned threads,
                                const std::function<void(std::size_t, std::size_t)>& on_done) {
  const std::size_t n = spec.jobs.size();
  LocalRunResult out;
  out.lines.resize(n);
  std::vector<std::string> errors(n);
  std::mutex done_mutex;
  std::size_t done = 0;
  run_indexed_jobs(n, threads, [&](std::size_t k) {
    try {
      out.lines[k] = run_job_line(spec, k, registry);
    } catch (const std::exception& e) {
      errors[k] = "job " + std::to_string(k) + ": " + e.what();
    }
    std::lock_guard<std::mutex> lock(done_mutex);
    ++done;
    if (on_done) on_done(done, n);
  });
  for (std::string& e : errors)
    if (!e.empty()) out.errors.push_back(std::move(e));
  return out;
}

std::string job_result_file(const std::string& results_dir, std::size_t job, std::size_t jobs) {
  const int width = static_cast<int>(std::to_string(jobs > 0 ? jobs - 1 : 0).size());
  char name[64];
  std::snprintf(name, sizeof name, "job-%0*zu.json", width, job);
  return (std::filesystem::path(results_dir) / name).string();
}

void write_file_atomically(const std::string& file, const std::string& text) {
  const std::string temporary = file + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error(file + ": cannot write");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(file + ": cannot write (rename failed)");
  }
}

}  // namespace mpcgen::sim::sweep
