// mpcsim: drive one generated controller variant around a road and print its indicator row.
#include <CLI/CLI.hpp>

#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "mpcgen/sim/centre_line_csv.h"
#include "mpcgen/sim/closed_loop.h"
#include "mpcgen/sim/run_log_csv.h"
#include "mpcgen/sim/run_plots.h"
#include "mpcgen/sim/thesis_corner.h"
#include "mpcgen/sim/thesis_report.h"
#include "mpcgen/sim/variant_registry.h"

using namespace mpcgen::sim;

int main(int argc, char** argv) {
  CLI::App app{"Closed-loop simulation of a generated MPC variant (thesis chapter 6)."};
  std::string variant = "kin_lat_hp25", plant_name = "linear", path_name = "corner";
  std::string strategy_name = "auto", profile_name = "vmax", heading_name = "yaw", log_file, markdown_file, plots_prefix;
  double cruise_speed = 0.0, v_cap = 10.0, profile_mu = 0.0, transition = CornerGeometry{}.transition_length, offset = 0.0, max_time = 60.0;
  bool list = false, no_header = false, thesis = false;
  app.add_option("-c,--variant", variant, "controller variant (see --list)");
  app.add_option("-p,--plant", plant_name, "plant: kinematic, linear (dynamic, linear tyres), pacejka");
  app.add_option("-r,--path", path_name, "'corner' (thesis test corner) or a CSV centre line x,y[,width]");
  app.add_option("-s,--strategy", strategy_name,
                 "decoupled, coupled or cruise; auto = coupled if the variant commands a, cruise if "
                 "--cruise-speed is given, else decoupled");
  app.add_option("--profile", profile_name, "speed profile: vmax (thesis 5.7.1) or braking (5.7.3)");
  app.add_option("--kinematic-heading", heading_name,
                 "what kinematic variants get as psi and v on a slipping plant: yaw (psi, vx) or course "
                 "(psi + atan(vy/vx), |v|)");
  app.add_option("--cruise-speed", cruise_speed, "constant speed for the cruise strategy [m/s]");
  app.add_option("--v-cap", v_cap, "straight-road speed limit of the profile [m/s]");
  app.add_option("--profile-mu", profile_mu, "friction the speed profile assumes (default: the road's mu)");
  app.add_option("--transition", transition,
                 "clothoid length at each end of the test corner's arc [m] (0: the curvature steps)");
  app.add_option("--offset", offset, "initial lateral offset, left positive [m]");
  app.add_option("--max-time", max_time, "give up after this simulated time [s]");
  app.add_option("--log", log_file, "write the per-step CSV log here");
  app.add_option("--plots", plots_prefix, "write PREFIX_path.png, PREFIX_speed.png, PREFIX_steering.png (with --thesis: PREFIX<run>_...)");
  app.add_flag("--thesis", thesis, "run every thesis table configuration this build has a variant for");
  app.add_option("--markdown", markdown_file, "with --thesis: write the comparison tables (markdown) here");
  app.add_flag("--list", list, "list the controller variants in this build and exit");
  app.add_flag("--no-header", no_header, "print the indicator row only");
  CLI11_PARSE(app, argc, argv);

  try {
    VariantRegistry& registry = generated_variants();
    if (list) {
      for (const std::string& name : registry.names()) std::cout << name << "\n";
      return 0;
    }
    const VehicleParams params;
    CornerGeometry corner;
    corner.transition_length = transition;
    if (thesis) {
      const Path path = make_thesis_corner(corner);
      const KinematicHeading heading = parse_kinematic_heading(heading_name);
      const auto comparisons =
          run_thesis_reproduction(registry, path, params, &std::cout, !plots_prefix.empty(), heading);
      if (!plots_prefix.empty())
        for (const ThesisComparison& c : comparisons)
          if (c.built) write_run_plots(plots_prefix + thesis_run_slug(*c.run), path, c.result);
      if (!markdown_file.empty()) {
        std::ofstream out(markdown_file);
        out << thesis_comparison_markdown(comparisons, params, corner, heading);
        if (!out) throw std::runtime_error(markdown_file + ": cannot write");
      }
      return 0;
    }
    std::unique_ptr<Controller> controller = registry.create(variant);
    const Path path = path_name == "corner" ? make_thesis_corner(corner) : load_centre_line_csv(path_name);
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
    scenario.profile_settings.gravity = params.gravity;
    scenario.initial_offset = offset;
    scenario.max_time = max_time;
    scenario.record_log = !log_file.empty() || !plots_prefix.empty();

    const RunResult run = run_closed_loop(path, *plant, *controller, scenario, params);
    if (!no_header) std::cout << indicator_table_header() << "\n";
    std::cout << indicator_table_row(run) << "\n";
    if (!log_file.empty()) write_run_log_csv(log_file, run);
    if (!plots_prefix.empty()) write_run_plots(plots_prefix, path, run);
    return run.indicators.failure() ? 2 : 0;
  } catch (const std::exception& e) {
    std::cerr << "mpcsim: " << e.what() << "\n";
    return 1;
  }
}
