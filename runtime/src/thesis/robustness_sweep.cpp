#include "mpcgen/sim/thesis/robustness_sweep.h"

#include <algorithm>
#include <sstream>

#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/report/run_log_csv.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/sweep/indexed_jobs.h"

namespace mpcgen::sim {
namespace {

const char* plant_label(PlantKind p) {
  switch (p) {
    case PlantKind::kKinematic: return "kinematic";
    case PlantKind::kDynamicLinear: return "linear tyres";
    case PlantKind::kDynamicPacejka: return "Pacejka";
  }
  return "?";
}

RobustnessRun run_one(const VariantRegistry& registry, const std::string& variant, PlantKind plant_kind,
                      double offset, double speed, double transition) {
  CornerGeometry corner;
  corner.transition_length = transition;
  const Path path = make_thesis_corner(corner);
  const VehicleParams params;
  std::unique_ptr<Controller> controller = registry.create(variant);
  std::unique_ptr<Plant> plant = make_plant(plant_kind, params);
  Scenario scenario;
  scenario.strategy = controller->commands_acceleration() ? Strategy::kCoupled : Strategy::kDecoupled;
  scenario.profile = ProfileKind::kVmax;
  scenario.profile_settings.v_cap = speed;
  scenario.profile_settings.mu = params.mu;
  scenario.profile_settings.gravity = params.gravity;
  scenario.initial_offset = offset;
  scenario.record_log = false;  // the indicators carry all the sweep reports, the steering rate included
  const RunResult run = run_closed_loop(path, *plant, *controller, scenario, params);
  return {variant,
          plant_kind,
          offset,
          speed,
          transition,
          !run.indicators.failure() && run.indicators.nonoptimal_steps == 0,
          run.indicators.max_steering_rate_deg_s,
          run.indicators.zmax_cm,
          indicator_verdict(run.indicators)};
}

struct Tally {
  int recovered = 0, runs = 0;
  double max_rate = 0.0;
  void add(const RobustnessRun& r) {
    recovered += r.recovered ? 1 : 0;
    ++runs;
    max_rate = std::max(max_rate, r.max_rate_deg_s);
  }
  std::string text() const { return std::to_string(recovered) + "/" + std::to_string(runs); }
};

std::string grid_text(const std::vector<double>& values, const char* unit) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : ", ") + number_text("%g", v);
  return out + " " + unit;
}

}  // namespace

RobustnessSweep run_robustness_sweep(const VariantRegistry& registry, const RobustnessGrid& grid) {
  RobustnessSweep sweep;
  sweep.grid = grid;
  if (sweep.grid.variants.empty()) sweep.grid.variants = registry.thesis_study_names();
  struct Job { std::string variant; PlantKind plant; double speed, transition, offset; };
  std::vector<Job> jobs;
  for (const std::string& v : sweep.grid.variants) {
    if (!registry.contains(v)) registry.create(v);  // throws, listing the known names
    for (PlantKind p : sweep.grid.plants)
      for (double speed : sweep.grid.speeds)
        for (double transition : sweep.grid.transitions)
          for (double offset : sweep.grid.offsets) jobs.push_back({v, p, speed, transition, offset});
  }
  sweep.runs.resize(jobs.size());
  // Independent closed loops: one worker per core, each taking the next job; results land in job
  // order, so the report does not depend on the scheduling.
  sweep::run_indexed_jobs(jobs.size(), grid.threads, [&](std::size_t k) {
    const Job& j = jobs[k];
    sweep.runs[k] = run_one(registry, j.variant, j.plant, j.offset, j.speed, j.transition);
  });
  return sweep;
}

std::string robustness_text(const RobustnessSweep& sweep) {
  std::ostringstream out;
  out << "Recovered runs per variant and plant (offsets " << grid_text(sweep.grid.offsets, "m") << "; speeds "
      << grid_text(sweep.grid.speeds, "m/s") << "; transitions " << grid_text(sweep.grid.transitions, "m") << ")\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-20s", "variant");
  out << line;
  for (PlantKind p : sweep.grid.plants) {
    std::snprintf(line, sizeof line, " %13s", plant_label(p));
    out << line;
  }
  out << "  max rate [deg/s]\n";
  for (const std::string& v : sweep.grid.variants) {
    std::snprintf(line, sizeof line, "%-20s", v.c_str());
    out << line;
    Tally all;
    for (PlantKind p : sweep.grid.plants) {
      Tally t;
      for (const RobustnessRun& r : sweep.runs)
        if (r.variant == v && r.plant == p) t.add(r), all.add(r);
      std::snprintf(line, sizeof line, " %13s", t.text().c_str());
      out << line;
    }
    out << "  " << number_text("%.1f", all.max_rate) << "\n";
  }
  return out.str();
}

std::string robustness_markdown(const RobustnessSweep& sweep, const std::string& command) {
  const RobustnessGrid& g = sweep.grid;
  std::ostringstream md;
  md << "# Robustness sweep\n\n"
     << "Produced by `" << command << "` (" << sweep.runs.size() << " closed loops).\n\n"
     << "Every variant drives the thesis corner (R = 7 m, 200 deg) with the vmax speed profile "
        "(decoupled with the PI loop, or coupled where the variant commands the acceleration), "
        "starting left of the centre line, over the grid: initial offset "
     << grid_text(g.offsets, "m") << "; straight-road speed " << grid_text(g.speeds, "m/s")
     << "; clothoid length at each end of the arc " << grid_text(g.transitions, "m")
     << " (0: the curvature steps). A run is *recovered* when the car completes the road without "
        "leaving it (|offset| <= 1 m), ends within 0.25 m of the centre line and every solve is "
        "optimal. The last column is the fastest change of the steering actually applied to the "
        "car over all the variant's runs (the descriptions allow 40 deg/s, the first step included).\n\n";
  md << "## Recovered runs per plant\n\n| variant |";
  for (PlantKind p : g.plants) md << " " << plant_label(p) << " |";
  md << " kinematic + linear tyres, speeds <= 10 m/s | fastest applied steering [deg/s] |\n| --- |";
  for (std::size_t i = 0; i < g.plants.size(); ++i) md << " ---: |";
  md << " ---: | ---: |\n";
  for (const std::string& v : g.variants) {
    md << "| " << v << " |";
    Tally all, design;
    for (PlantKind p : g.plants) {
      Tally t;
      for (const RobustnessRun& r : sweep.runs)
        if (r.variant == v && r.plant == p) {
          t.add(r), all.add(r);
          if (p != PlantKind::kDynamicPacejka && r.speed <= 10.0) design.add(r);
        }
      md << " " << t.text() << " |";
    }
    md << " " << design.text() << " | " << number_text("%.1f", all.max_rate) << " |\n";
  }
  for (PlantKind p : g.plants) {
    md << "\n## " << plant_label(p) << " plant: recovered runs per speed and offset (of "
       << g.transitions.size() << " transitions)\n\n| variant |";
    for (double s : g.speeds)
      for (double o : g.offsets) md << " " << number_text("%g", s) << " m/s, " << number_text("%g", o) << " m |";
    md << "\n| --- |";
    for (std::size_t i = 0; i < g.speeds.size() * g.offsets.size(); ++i) md << " ---: |";
    md << "\n";
    for (const std::string& v : g.variants) {
      md << "| " << v << " |";
      for (double s : g.speeds)
        for (double o : g.offsets) {
          Tally t;
          for (const RobustnessRun& r : sweep.runs)
            if (r.variant == v && r.plant == p && r.speed == s && r.offset == o) t.add(r);
          md << " " << t.text() << " |";
        }
      md << "\n";
    }
  }
  return md.str();
}

}  // namespace mpcgen::sim
