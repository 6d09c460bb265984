#include "mpcgen/sim/control/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace mpcgen::sim {

Strategy parse_strategy(const std::string& text) {
  if (text == "decoupled") return Strategy::kDecoupled;
  if (text == "coupled") return Strategy::kCoupled;
  if (text == "cruise") return Strategy::kCruise;
  throw std::invalid_argument("unknown strategy '" + text + "' (expected decoupled, coupled or cruise)");
}

KinematicHeading parse_kinematic_heading(const std::string& text) {
  if (text == "yaw") return KinematicHeading::kYaw;
  if (text == "course") return KinematicHeading::kCourse;
  throw std::invalid_argument("unknown kinematic heading '" + text + "' (expected yaw or course)");
}

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::kDecoupled: return "decoupled";
    case Strategy::kCoupled: return "coupled";
    case Strategy::kCruise: return "cruise";
  }
  return "?";
}

const char* to_string(ProfileKind p) {
  switch (p) {
    case ProfileKind::kVmax: return "vmax";
    case ProfileKind::kBraking: return "braking";
    case ProfileKind::kConstant: return "constant";
  }
  return "?";
}

namespace {

void check_compatible(const Controller& c, Strategy s) {
  if (s == Strategy::kCoupled && !c.commands_acceleration())
    throw std::invalid_argument(c.name() + " has no acceleration input: it cannot run the coupled strategy");
  if (s != Strategy::kCoupled && c.commands_acceleration())
    throw std::invalid_argument(c.name() + " commands the acceleration: run it with the coupled strategy");
}

// The vehicle starts on the first waypoint (shifted left by `offset`), aligned with the road, at
// the reference speed, in the steady state of the road's initial curvature.
VehicleState initial_state(const Path& path, const SpeedProfile& profile, double offset) {
  const Waypoint& w = path[0];
  VehicleState s;
  s.X = w.x - offset * std::sin(w.heading);
  s.Y = w.y + offset * std::cos(w.heading);
  s.psi = w.heading;
  s.vx = profile.speed[0];
  s.r = s.vx * w.curvature;
  return s;
}

}  // namespace

RunResult run_closed_loop(const Path& path, Plant& plant, Controller& controller,
                          const Scenario& scenario, const VehicleParams& params) {
  using Clock = std::chrono::steady_clock;
  check_compatible(controller, scenario.strategy);

  RunResult result;
  result.controller = controller.name();
  result.plant = plant.name();
  result.path = path.name();
  result.strategy = to_string(scenario.strategy);
  const ProfileKind profile_kind =
      scenario.strategy == Strategy::kCruise ? ProfileKind::kConstant : scenario.profile;
  result.profile = to_string(profile_kind);
  result.speed_profile = make_speed_profile(path, profile_kind, scenario.profile_settings);
  const SpeedProfile& profile = result.speed_profile;

  const double ts = controller.sampling_time();
  const std::size_t stages = static_cast<std::size_t>(controller.horizon()) + 1;
  const std::vector<double> stage_times = controller.stage_times();
  bool uniform_stages = stage_times.size() == stages;
  for (std::size_t i = 0; uniform_stages && i < stages; ++i)
    uniform_stages = std::fabs(stage_times[i] - static_cast<double>(i) * ts) <= 1e-9 * ts * static_cast<double>(i + 1);
  WaypointFinder finder(path, scenario.search);
  ReferenceBuilder builder(path, profile, params, controller.reference_model(),
                           scenario.acceleration_limits);
  PiSpeedController pi(scenario.pi);
  const bool course_heading = scenario.kinematic_heading == KinematicHeading::kCourse &&
                              controller.reference_model() == ReferenceModel::kKinematic;
  controller.reset();
  plant.reset(initial_state(path, profile, scenario.initial_offset));

  // All per-step buffers are sized once here so the timed step does not allocate.
  WaypointSelection selection;
  selection.index.reserve(stages);
  selection.s.reserve(stages);
  std::vector<StageReference> refs;
  refs.reserve(stages);
  IndicatorAccumulator indicators(path.size());
  const std::size_t max_steps = static_cast<std::size_t>(std::ceil(scenario.max_time / ts));
  if (scenario.record_log) result.log.reserve(max_steps);

  Command u_prev{reference_steering(params, controller.reference_model(), path[0].curvature,
                                    profile.speed[0]),
                 0.0};
  bool completed = false;
  double final_offset = 0.0, t = 0.0, distance = 0.0, lap_start = 0.0;
  for (std::size_t step = 0; step < max_steps; ++step) {
    const VehicleState x = plant.state();

    const auto t0 = Clock::now();
    const double step_distance = std::max(x.vx, 0.1) * ts;
    finder.find(x.X, x.Y, step_distance, stages, selection);
    const std::size_t nearest = selection.index[0];
    // The horizon runs off the path: the drive is over (without one control step nothing was
    // driven: a road shorter than a horizon).
    auto end_of_drive = [&] {
      completed = step > 0;
      final_offset = lateral_offset(path, nearest, x.X, x.Y);
      distance = selection.s[0];
    };
    if (scenario.lap_length > 0.0 &&
        selection.s[0] >= static_cast<double>(result.lap_times.size() + 1) * scenario.lap_length) {
      result.lap_times.push_back(t - lap_start);
      lap_start = t;
    }
    if (selection.reached_end || (scenario.finish_distance > 0.0 && selection.s[0] >= scenario.finish_distance)) {
      end_of_drive();
      break;
    }
    builder.build(selection, x.psi, refs);
    Command u;
    if (scenario.strategy != Strategy::kCoupled) u.a = pi.update(refs[0].v, x.vx, ts);
    // A horizon of unequal stages looks 1 s or more ahead, where references spaced at constant
    // speed would run up to a t^2 / 2 (2.8 m after 1.05 s at -5 m/s^2) ahead of the braking car's prediction:
    // its stages always follow the planned acceleration, at their start times t_i.
    if (scenario.accelerated_stages || !uniform_stages) {
      const double planned = scenario.strategy == Strategy::kCoupled ? u_prev.a : u.a;
      if (uniform_stages)
        space_stages_for_acceleration(path, step_distance / ts, planned, ts, selection);
      else
        space_stages_at_times(path, step_distance / ts, planned, stage_times, selection);
      if (selection.reached_end) {  // the longer horizon runs off the path first
        end_of_drive();
        break;
      }
      builder.build(selection, x.psi, refs);
    }
    if (scenario.strategy != Strategy::kCoupled)
      for (StageReference& r : refs) r.a_param = u.a;  // the MPC predicts with the PI's output
    VehicleState measured = x;
    if (course_heading) {
      measured.psi = x.psi + std::atan2(x.vy, x.vx);
      measured.vx = std::hypot(x.vx, x.vy);
    }
    const ControllerOutput out = controller.compute({measured, refs, u_prev});
    u.delta = out.u.delta;
    if (scenario.strategy == Strategy::kCoupled) u.a = out.u.a;
    const auto t1 = Clock::now();

    const double offset = lateral_offset(path, nearest, x.X, x.Y);
    final_offset = offset;
    distance = selection.s[0];
    const double step_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    const bool optimal = out.status == 0;
    indicators.add_steering_rate((u.delta - u_prev.delta) / ts);
    const double edge = offset >= 0.0 ? path[nearest].width_left : path[nearest].width_right;
    const bool off_road = std::fabs(offset) > edge;
    if (off_road && !result.departure) result.departure = RoadDeparture{t, selection.s[0], x.X, x.Y, offset, edge};
    indicators.add_step(nearest, offset, edge, step_us, u.delta - refs[0].delta,
                        u.a - refs[0].a, x.vx - refs[0].v, out.iterations, optimal, out.deadline);
    if (scenario.record_log)
      result.log.push_back({t, selection.s[0], nearest, x.X, x.Y, x.psi, x.vx, x.vy, x.r, u.delta, u.a,
                            refs[0].delta, refs[0].v, refs[0].a, offset, step_us, out.iterations,
                            out.status});
    if (!std::isfinite(offset) || std::fabs(offset) > scenario.abort_offset) break;
    if (off_road && scenario.stop_on_leaving_road) break;

    plant.advance(u, ts);
    u_prev = u;
    t += ts;
  }
  result.indicators = indicators.finish(completed, final_offset, scenario.reentry_tolerance, t, distance);
  return result;
}

}  // namespace mpcgen::sim
