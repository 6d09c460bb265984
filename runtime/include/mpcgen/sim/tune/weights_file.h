// Run-time weights by name, as mpcsim tune writes them and mpcsim --weights reads them: the
// controller's run-time values ("Q.X", "R.delta", "tube_soft.weight", Controller::runtime_values)
// and the PI speed gains ("pi.kp", "pi.ki"). Format: docs/simulator.md "Tuning".
#pragma once

#include <string>
#include <vector>

#include "mpcgen/sim/control/controller.h"
#include "mpcgen/sim/control/pi_speed_controller.h"

namespace mpcgen::sim::tune {

struct NamedWeight {
  std::string name;
  double value = 0.0;
  int line = 0, column = 0;  // where the file writes it (0: not from a file)
};

struct WeightsFile {
  std::string file;
  std::string variant;
  int variant_line = 0, variant_column = 0;  // where the file writes it (0: not from a file)
  std::vector<NamedWeight> weights;
};

// The names a controller takes: its run-time values, then pi.kp and pi.ki.
std::vector<std::string> weight_names(const Controller& controller);
bool is_pi_gain(const std::string& name);
// The value `name` has before any override (the description's default, PiSettings' gain).
double default_weight(const Controller& controller, const PiSettings& pi, const std::string& name);

// Sets every weight on the controller or the PI settings. Throws std::invalid_argument naming
// an unknown weight (with its file place when it has one) and the names the controller takes.
void apply_weights(const std::vector<NamedWeight>& weights, const std::string& file, Controller& controller,
                   PiSettings& pi);

// Reads a weights file (YAML: `variant:` and a `weights:` mapping of name: value). Throws
// sweep::SpecError with the file, line and column of what is wrong.
WeightsFile load_weights_file(const std::string& file);
// The file's text, every value with 17 significant digits (so it reloads exactly); `comment`
// lines go first, each prefixed with "# ".
std::string weights_file_text(const WeightsFile& weights, const std::vector<std::string>& comment);

}  // namespace mpcgen::sim::tune
