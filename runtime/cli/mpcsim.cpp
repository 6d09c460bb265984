// mpcsim: drive one generated controller variant around a road and print its indicator row.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "mpcgen/sim/cli/flag_checks.h"
#include "mpcgen/sim/road/centre_line_csv.h"
#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/report/run_log_csv.h"
#include "mpcgen/sim/thesis/robustness_sweep.h"
#include "mpcgen/sim/report/run_plots.h"
#include "mpcgen/sim/road/thesis_corner.h"
#include "mpcgen/sim/road/track.h"
#include "mpcgen/sim/vehicle/vehicle_file.h"
#include "mpcgen/sim/thesis/thesis_report.h"
#include "mpcgen/sim/thesis/thesis_sensitivity.h"
#include "mpcgen/sim/control/variant_registry.h"
#include "mpcgen/sim/tune/thesis_retune.h"
#include "mpcgen/sim/tune/weights_file.h"
#include "sweep_commands.h"
#include "tune_command.h"

using namespace mpcgen::sim;
using mpcgen::sim::cli::finite_within;
using mpcgen::sim::cli::non_empty;

namespace {

// The command as typed, with the program's path reduced to its name (so the report does not
// depend on where the build directory is).
std::string command_line(int argc, char** argv) {
  std::string cmd = std::filesystem::path(argv[0]).filename().string();
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    const bool quote = arg.empty() || arg.find_first_of(" \t'\"$`\\") != std::string::npos;
    cmd += " " + (quote ? "'" + arg + "'" : arg);
  }
  return cmd;
}

// "AMD EPYC, 2 logical CPUs" from /proc/cpuinfo where there is one.
std::string machine_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      model = line.substr(line.find(':') + 1);
      model.erase(0, model.find_first_not_of(" \t"));
      break;
    }
  const unsigned cpus = std::thread::hardware_concurrency();
  std::string out = model;
  if (cpus > 0) out += (out.empty() ? "" : ", ") + std::to_string(cpus) + " logical CPUs";
  return out;
}

// `file` relative to the directory of `markdown` (both as given on the command line).
std::string link_from(const std::string& markdown, const std::string& file) {
  namespace fs = std::filesystem;
  if (markdown.empty()) return file;
  const fs::path base = fs::absolute(markdown).lexically_normal().parent_path();
  return fs::absolute(file).lexically_normal().lexically_relative(base).generic_string();
}

int run_thesis(const VariantRegistry& registry, const ReproductionSetup& setup, const std::string& markdown_file,
               const std::string& plots_prefix, const std::string& retuned_dir, const std::string& shown_retuned_dir,
               bool sensitivity, const std::string& command) {
  const auto start = std::chrono::steady_clock::now();
  ThesisReproduction rep = run_thesis_reproduction(registry, setup);
  if (!retuned_dir.empty()) mpcgen::sim::tune::run_retuned_table(rep, registry, retuned_dir, shown_retuned_dir);
  const std::vector<ConclusionResult> conclusions = evaluate_thesis_conclusions(rep);
  ReportContext context;
  context.command = command;
  context.machine = machine_description();
  std::string sensitivity_text;
  if (sensitivity) {
    const ThesisSensitivity study = run_thesis_sensitivity(registry, setup, &std::cerr);
    context.sensitivity_section = thesis_sensitivity_markdown(study);
    sensitivity_text = thesis_sensitivity_text(study);
  }
  if (!plots_prefix.empty()) {
    const std::filesystem::path dir = std::filesystem::path(plots_prefix + "x").parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    const Path path = make_thesis_corner(setup.corner);
    for (const ThesisComparison& c : rep.runs) {
      if (!c.built || !c.run->figure) continue;
      std::vector<std::string>& links = context.plots[c.run];
      for (const std::string& file : write_run_plots(plots_prefix + thesis_run_slug(*c.run), path, c.result))
        links.push_back(link_from(markdown_file, file));
    }
  }
  std::cout << thesis_reproduction_text(rep, conclusions) << sensitivity_text;
  if (!markdown_file.empty()) {
    const std::string temporary = markdown_file + ".tmp";
    {
      std::ofstream out(temporary);
      out << thesis_reproduction_markdown(rep, conclusions, context);
      if (!out) throw std::runtime_error(markdown_file + ": cannot write");
    }
    std::filesystem::rename(temporary, markdown_file);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char elapsed[32];
  std::snprintf(elapsed, sizeof elapsed, "%.1f s", seconds);
  std::cout << "\nmpcsim --thesis: " << thesis_summary_line(rep, conclusions) << " (" << elapsed << ")\n";
  return 0;
}

int run_robustness(const VariantRegistry& registry, const std::string& markdown_file, const std::string& command) {
  const auto start = std::chrono::steady_clock::now();
  const RobustnessSweep sweep = run_robustness_sweep(registry, RobustnessGrid{});
  std::cout << robustness_text(sweep);
  if (!markdown_file.empty()) {
    const std::string temporary = markdown_file + ".tmp";
    {
      std::ofstream out(temporary);
      out << robustness_markdown(sweep, command);
      if (!out) throw std::runtime_error(markdown_file + ": cannot write");
    }
    std::filesystem::rename(temporary, markdown_file);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "\nmpcsim --robustness: " << sweep.runs.size() << " runs (" << static_cast<int>(seconds) << " s)\n";
  return 0;
}

// The run's outcome beyond the indicator row: laps, speed tracking, where it left the road, and
// why an unfinished run stopped.
void print_run_summary(const RunResult& run, const Scenario& scenario, double road_length) {
  const Indicators& k = run.indicators;
  if (!run.lap_times.empty()) {
    std::printf("lap times [s]:");
    for (double t : run.lap_times) std::printf(" %.2f", t);
    std::printf("\n");
  }
  std::printf("vdev: %.3f m/s (mean |vx - v_ref|), distance %.1f of %.1f m in %.2f s\n", k.vdev, k.distance, road_length,
              k.time);
  if (run.departure) {
    const RoadDeparture& d = *run.departure;
    std::printf("left the road at s = %.2f m, t = %.2f s, (x, y) = (%.2f, %.2f) m: %.2f m %s of the centre line, "
                "the edge is at %.2f m%s\n",
                d.s, d.t, d.x, d.y, std::fabs(d.offset), d.offset >= 0.0 ? "left" : "right", d.edge,
                scenario.stop_on_leaving_road ? " (the run ends there; --keep-driving continues)" : "");
  } else if (!k.completed && !k.no_steps() && k.time + 1e-9 >= scenario.max_time) {
    std::printf("unfinished: --max-time %.6g s ended the run at s = %.1f of %.1f m; give a longer --max-time\n",
                scenario.max_time, k.distance, road_length);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "sweep") return sweep_command(argc - 1, argv + 1, command_line(argc, argv));
  if (argc > 1 && std::string(argv[1]) == "tune") return tune_command(argc - 1, argv + 1, command_line(argc, argv));
  if (argc > 1 && std::string(argv[1]) == "merge") return merge_command(argc - 1, argv + 1, command_line(argc, argv));
  CLI::App app{"Closed-loop simulation of a generated MPC variant (thesis chapter 6)."};
  app.option_defaults()->always_capture_default();  // --help shows every default
  std::string variant = "kin_lat_hp25", plant_name = "linear", path_name = "corner";
  std::string strategy_name = "auto", profile_name = "vmax", heading_name = "course", log_file, markdown_file, plots_prefix;
  double cruise_speed = 0.0, v_cap = 10.0, profile_mu = 0.0, transition = CornerGeometry{}.transition_length, offset = 0.0, max_time = 60.0;
  bool list = false, no_header = false, thesis = false, robustness = false, accelerated_stages = false;
  bool sensitivity = false;
  std::string vehicle_name = "srx", closure_name = "auto";
  double friction_margin = 0.85, spacing = TrackSettings{}.spacing, smoothing = 0.0;
  int laps = 1;
  bool keep_driving = false;
  auto* variant_option = app.add_option("-c,--variant", variant, "controller variant (see --list)");
  std::string weights_file;
  auto* weights_option = app.add_option(
      "--weights", weights_file,
      "run-time weights and PI gains from this file (what mpcsim tune writes); its variant unless -c is given")
      ->check(non_empty("a file name"));
  app.add_option("-p,--plant", plant_name, "plant: kinematic, linear (dynamic, linear tyres), pacejka");
  app.add_option("-r,--path", path_name,
                 "'corner' (thesis test corner) or a CSV centre line: x,y | x,y,width | x,y,w_right,w_left "
                 "(the racetrack-database layout)")
      ->check(non_empty("a path: 'corner' or a CSV file"));
  app.add_option("--laps", laps, "laps of a closed track")->check(CLI::Range(1, 1000));
  app.add_option("--closure", closure_name,
                 "auto (closed when the last point is within 3 spacings of the first), open or closed");
  app.add_option("--spacing", spacing, "waypoint spacing of the resampled centre line [m]")
      ->check(finite_within(0.0, 100.0, true));
  app.add_option("--smoothing", smoothing,
                 "smoothing length of the centre-line spline [m]: wiggles this long keep half their amplitude; "
                 "0 = max(2 wheelbases, 10 x the median spacing of the points), -1 = no smoothing penalty")
      ->check(finite_within(-1.0, 1e4));
  app.add_flag("--keep-driving", keep_driving, "keep simulating after the car leaves the road (default: the run ends)");
  app.add_option("--vehicle", vehicle_name, "vehicle and tyre parameters: srx (the thesis car), f1tenth (1:10) or FILE.yaml");
  app.add_option("--friction-margin", friction_margin,
                 "fraction of mu g the speed profile plans as lateral acceleration in corners (--thesis keeps 1)")
      ->check(finite_within(0.0, 1.0, true));
  app.add_option("-s,--strategy", strategy_name,
                 "decoupled, coupled or cruise; auto = coupled if the variant commands a, cruise if "
                 "--cruise-speed is given, else decoupled");
  app.add_option("--profile", profile_name, "speed profile: vmax (thesis 5.7.1) or braking (5.7.3)");
  app.add_option("--kinematic-heading", heading_name,
                 "what kinematic variants get as psi and v on a slipping plant: course (default: the direction "
                 "of travel psi + atan(vy/vx) and the total speed, what the slip-free kinematic model describes) "
                 "or yaw (psi and vx)");
  app.add_option("--cruise-speed", cruise_speed, "constant speed for the cruise strategy [m/s]")
      ->check(finite_within(0.0, 100.0));
  app.add_option("--v-cap", v_cap, "straight-road speed limit of the profile [m/s]")
      ->check(finite_within(0.0, 100.0, true));
  app.add_option("--profile-mu", profile_mu, "friction the speed profile assumes (default: the road's mu)")
      ->check(finite_within(0.0, 3.0));
  app.add_option("--transition", transition,
                 "clothoid length at each end of the test corner's arc [m] (0: the curvature steps)")
      ->check(finite_within(0.0, 1000.0));
  app.add_flag("--accelerated-stages", accelerated_stages,
               "space the horizon's stages by the planned acceleration (v t + a t^2/2) instead of v Ts apart "
               "(Algorithm 1); not in the thesis");
  app.add_option("--offset", offset, "initial lateral offset, left positive [m]")->check(finite_within(-100.0, 100.0));
  app.add_option("--max-time", max_time, "give up after this simulated time [s]")
      ->check(finite_within(0.0, 1e5, true));
  int deadline_changes = 0;
  auto* deadline_option =
      app.add_option("--deadline-changes", deadline_changes,
                     "deadline mode: at most this many active-set changes per solve; a solve that hits it "
                     "applies the solver's fallback input (counted as deadline=N in the result)")
          ->check(CLI::Range(1, 1000000));
  app.add_option("--log", log_file, "write the per-step CSV log here")->check(non_empty("a file name"));
  app.add_option("--plots", plots_prefix,
                 "write PREFIX_path.png, PREFIX_speed.png, PREFIX_steering.png (with --thesis: PREFIX<run>_*.png "
                 "for a few representative runs; PREFIX may be a directory ending in /)")
      ->check(non_empty("a file name prefix"));
  app.add_flag("--thesis", thesis,
               "run every configuration of the thesis's Tables 6.5.1-7.4.1, print them beside the thesis's "
               "figures with a verdict on each of its conclusions");
  app.add_flag("--sensitivity", sensitivity,
               "with --thesis: also rerun the tables with each unknown assumption changed (corner, car, first-step "
               "rate row, waypoint spacing) and search the set closest to the thesis's kinematic tables");
  app.add_flag("--robustness", robustness,
               "run every variant from initial offsets 0-0.9 m at 5-15 m/s through corners with 0-6 m transitions "
               "on the three plants and print the recoveries and the fastest applied steering");
  app.add_option("--markdown", markdown_file,
                 "with --thesis: write the report (tables, plots, verdicts, assumptions) here, e.g. "
                 "docs/thesis-reproduction.md; with --robustness: the sweep's tables, e.g. docs/robustness.md")
      ->check(non_empty("a file name"));
  // The checked-in weights of the source tree, so the report finds them from any directory.
  std::string retuned_dir = MPCGEN_RETUNED_WEIGHTS_DIR;
  auto* retuned_option = app.add_option(
      "--retuned-weights", retuned_dir,
      "with --thesis: Table 7.3.1's weights retuned per speed (DIR/<run>.weights.yaml, written by "
      "runtime/thesis/retune.sh); 'none' reports one tuning only");  // (checked below: a directory or 'none')
  app.add_flag("--list", list, "list the controller variants in this build and exit");
  app.footer("Sweeps of many runs: mpcsim sweep SPEC.yaml ... and mpcsim merge LINES... (see their --help and "
             "docs/simulator.md \"Sweeps\"); tuning: mpcsim tune SPEC.yaml (\"Tuning\")");
  app.add_flag("--no-header", no_header, "print the indicator row only");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // --help is 0; every usage error is 1, as documented
  }

  try {
    VariantRegistry& registry = generated_variants();
    if (list) {
      for (const std::string& name : registry.names()) std::cout << name << "\n";
      return 0;
    }
    if (weights_option->count() > 0 && (robustness || thesis))
      throw std::invalid_argument("--weights applies to a single run, not to --thesis or --robustness");
    std::optional<tune::WeightsFile> weights;
    if (weights_option->count() > 0) {
      weights = tune::load_weights_file(weights_file);
      if (variant_option->count() == 0) variant = weights->variant;
      else if (variant != weights->variant)
        throw std::invalid_argument("--weights: " + weights_file + " holds weights of " + weights->variant +
                                    ", not of --variant " + variant);
    }
    if (sensitivity && !thesis) throw std::invalid_argument("--sensitivity applies to --thesis only");
    if (retuned_option->count() > 0 && !thesis)
      throw std::invalid_argument("--retuned-weights applies to --thesis only");
    if (retuned_option->count() > 0 && retuned_dir != "none" && !std::filesystem::is_directory(retuned_dir))
      throw std::invalid_argument("--retuned-weights: '" + retuned_dir + "' is not a directory");
    if (deadline_option->count() > 0 && (robustness || thesis))
      throw std::invalid_argument("--deadline-changes applies to a single run, not to --thesis or --robustness");
    // The reports read only their own flags; a single run reads all but those.
    using mpcgen::sim::cli::flag_not_read;
    if (robustness) {
      if (thesis) throw std::invalid_argument("--robustness and --thesis are two different reports: choose one");
      const std::string unread = flag_not_read(app, "--robustness", {"--robustness", "--markdown"});
      if (!unread.empty()) throw std::invalid_argument(unread);
      return run_robustness(registry, markdown_file, command_line(argc, argv));
    }
    if (thesis) {
      // (--vehicle and --accelerated-stages: rejected below with the reason, unless srx and off)
      const std::string unread =
          flag_not_read(app, "--thesis", {"--thesis", "--sensitivity", "--markdown", "--plots", "--retuned-weights",
                                          "--kinematic-heading", "--transition", "--vehicle", "--accelerated-stages"});
      if (!unread.empty()) throw std::invalid_argument(unread);
    } else if (!markdown_file.empty()) {
      throw std::invalid_argument("--markdown applies to --thesis or --robustness (a single run prints its row; --log "
                                  "writes its steps)");
    }
    const VehicleParams params = vehicle_from_option(vehicle_name);
    CornerGeometry corner;
    corner.transition_length = transition;
    if (thesis) {
      if (accelerated_stages)
        throw std::invalid_argument("--accelerated-stages does not apply to --thesis: the thesis's tables use "
                                    "Algorithm 1's spacing (supplementary runs S4 show the other)");
      if (vehicle_name != "srx")
        throw std::invalid_argument("--vehicle does not apply to --thesis: the thesis's variants are the Cadillac SRX's");
      ReproductionSetup setup;
      setup.params = params;
      setup.corner = corner;
      setup.heading = parse_kinematic_heading(heading_name);
      const bool no_retuning = retuned_dir == "none";
      return run_thesis(registry, setup, markdown_file, plots_prefix, no_retuning ? "" : retuned_dir,
                        retuned_option->count() > 0 ? retuned_dir : "runtime/thesis/retuned", sensitivity,
                        command_line(argc, argv));
    }
    std::unique_ptr<Controller> controller = registry.create(variant);
    if (deadline_option->count() > 0 && !controller->set_deadline_changes(deadline_changes))
      throw std::invalid_argument("--deadline-changes: " + variant + " has no deadline mode (regenerate it)");
    Path path;
    double lap_length = 0.0;
    if (path_name == "corner") {
      if (laps != 1) throw std::invalid_argument("--laps needs a closed track; the thesis corner is open");
      path = make_thesis_corner(corner);
    } else {
      const CentreLineSamples samples = read_centre_line_samples(path_name, 2.0, parse_track_closure(closure_name));
      TrackSettings track_settings;
      track_settings.spacing = spacing;
      track_settings.smoothing_length = smoothing;
      track_settings.wheelbase = params.wheelbase();
      const Track track = make_track(samples, track_settings);
      for (const std::string& w : track.warnings) std::cerr << "mpcsim: " << w << std::endl;
      if (!track.closed && laps != 1)
        throw std::invalid_argument("--laps " + std::to_string(laps) + ": " + path_name +
                                    " is an open road (its ends are apart; --closure closed if it is a track)");
      if (track.closed) {
        // Room past the finish for the longest horizon this harness drives (2 s at the cap speed).
        path = repeat_laps(track, laps, std::min(track.length, 2.0 * v_cap + 10.0));
        lap_length = track.length;
      } else {
        path = track.lap;
      }
      if (!no_header)
        std::printf("road: %s, %s, %.1f m%s, %zu waypoints %.3g m apart; points %.3g m apart (median), smoothing length "
                    "%.3g m, points %.2g mm RMS from the smoothed centre line\n",
                    path_name.c_str(), track.closed ? "closed" : "open", track.length, track.closed ? " per lap" : "",
                    track.lap.size(), track.length / static_cast<double>(track.closed ? track.lap.size() : track.lap.size() - 1),
                    track.input_spacing_median, track.smoothing_length, 1e3 * track.residual_rms);
    }
    std::unique_ptr<Plant> plant = make_plant(parse_plant_kind(plant_name), params);

    Scenario scenario;
    if (strategy_name == "auto")
      scenario.strategy = controller->commands_acceleration() ? Strategy::kCoupled
                          : cruise_speed > 0.0                ? Strategy::kCruise
                                                              : Strategy::kDecoupled;
    else
      scenario.strategy = parse_strategy(strategy_name);
    if (scenario.strategy == Strategy::kCruise && cruise_speed <= 0.0)
      throw std::invalid_argument("the cruise strategy needs --cruise-speed");
    scenario.profile = parse_profile_kind(profile_name);
    scenario.kinematic_heading = parse_kinematic_heading(heading_name);
    scenario.profile_settings.v_cap = v_cap;
    scenario.profile_settings.constant_speed = cruise_speed;
    scenario.profile_settings.mu = profile_mu > 0.0 ? profile_mu : params.mu;
    scenario.profile_settings.friction_margin = friction_margin;
    scenario.stop_on_leaving_road = !keep_driving;
    scenario.lap_length = lap_length;
    scenario.finish_distance = lap_length * laps;
    scenario.profile_settings.gravity = params.gravity;
    scenario.initial_offset = offset;
    scenario.accelerated_stages = accelerated_stages;
    scenario.max_time = max_time;
    scenario.record_log = !log_file.empty() || !plots_prefix.empty();
    if (weights) tune::apply_weights(weights->weights, weights_file, *controller, scenario.pi);

    const RunResult run = run_closed_loop(path, *plant, *controller, scenario, params);
    if (run.indicators.no_steps())
      std::cerr << "mpcsim: the run made no control step: the road ends within the first horizon at this speed\n";
    if (!no_header) std::cout << indicator_table_header() << "\n";
    std::cout << indicator_table_row(run) << "\n";
    if (!no_header) {
      std::cout.flush();
      print_run_summary(run, scenario, lap_length > 0.0 ? lap_length * laps : path.length());
    }
    if (!log_file.empty()) write_run_log_csv(log_file, run);
    if (!plots_prefix.empty()) write_run_plots(plots_prefix, path, run);
    return run.indicators.failure() ? 2 : 0;
  } catch (const std::exception& e) {
    std::cerr << "mpcsim: " << e.what() << "\n";
    return 1;
  }
}
