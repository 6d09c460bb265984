#include "mpcgen/sim/vehicle/vehicle_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace mpcgen::sim {

std::vector<std::string> vehicle_preset_names() { return {"srx", "f1tenth", "bmw320i"}; }

namespace {

// A car of a single-track model with F = mu C_S Fz alpha (CommonRoad's, f1tenth_gym's): cornering
// stiffness coefficients per newton of axle load at the tyre friction `tyre_mu`, which with the
// static axle loads give cf and cr. The road's friction stays VehicleParams' (the thesis's 0.7).
VehicleParams single_track_car(double mass, double yaw_inertia, double lf, double lr, double tyre_mu, double c_sf,
                               double c_sr) {
  VehicleParams p;
  p.mass = mass;
  p.yaw_inertia = yaw_inertia;
  p.lf = lf;
  p.lr = lr;
  p.cf = tyre_mu * c_sf * p.front_axle_load();
  p.cr = tyre_mu * c_sr * p.rear_axle_load();
  return p;
}

}  // namespace

VehicleParams vehicle_preset(const std::string& name) {
  if (name == "srx") return VehicleParams{};
  if (name == "f1tenth") {
    // f1tenth_gym (github.com/f1tenth/f1tenth_gym, gym/f110_gym/envs/f110_env.py): m = 3.74 kg,
    // I = 0.04712 kg m^2, lf = 0.15875 m, lr = 0.17145 m, mu = 1.0489 (tyre and road), C_Sf = 4.718,
    // C_Sr = 5.4562 1/rad.
    VehicleParams p = single_track_car(3.74, 0.04712, 0.15875, 0.17145, 1.0489, 4.718, 5.4562);
    p.mu = 1.0489;
    return p;
  }
  if (name == "bmw320i") {
    // CommonRoad vehicle models, vehicle 2 (M. Althoff, M. Koschi, S. Manzinger, "CommonRoad:
    // Composable benchmarks for motion planning on roads", IEEE IV 2017): m = 1093.3 kg,
    // Iz = 1791.6 kg m^2, lf = 1.156 m, lr = 1.422 m, tyre friction 1.048, C_Sf = C_Sr = 20.89 1/rad;
    // on the thesis's road.
    return single_track_car(1093.3, 1791.6, 1.156, 1.422, 1.048, 20.89, 20.89);
  }
  std::string known;
  for (const std::string& n : vehicle_preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown vehicle preset '" + name + "' (presets: " + known + ", or a YAML file)");
}

namespace {

std::string where(const std::string& file, const YAML::Mark& mark) {
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": error: ";
}

}  // namespace

VehicleParams parse_vehicle_yaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw VehicleFileError(where(file, e.mark) + e.msg);
  }
  if (!root.IsMap()) throw VehicleFileError(where(file, root.Mark()) + "expected a map of vehicle parameters");
  VehicleParams p;
  struct Key {
    const char* name;
    double* value;
    bool required;
  };
  const Key keys[] = {{"mass", &p.mass, true},       {"yaw_inertia", &p.yaw_inertia, true}, {"lf", &p.lf, true},
                      {"lr", &p.lr, true},           {"cf", &p.cf, true},                   {"cr", &p.cr, true},
                      {"mu", &p.mu, true},           {"pacejka_c", &p.pacejka_c, false},    {"pacejka_e", &p.pacejka_e, false},
                      {"gravity", &p.gravity, false}};
  std::vector<bool> seen(std::size(keys), false);
  for (const auto& entry : root) {
    const std::string name = entry.first.as<std::string>("");
    std::size_t k = 0;
    while (k < std::size(keys) && name != keys[k].name) ++k;
    if (k == std::size(keys)) {
      std::string known;
      for (const Key& key : keys) known += (known.empty() ? "" : ", ") + std::string(key.name);
      throw VehicleFileError(where(file, entry.first.Mark()) + "unknown key '" + name + "' (expected " + known + ")");
    }
    double v = 0.0;
    bool ok = entry.second.IsScalar();
    if (ok) {
      const std::string t = entry.second.Scalar();
      char* end = nullptr;
      v = std::strtod(t.c_str(), &end);
      ok = !t.empty() && end == t.c_str() + t.size() && std::isfinite(v) && v > 0.0;
    }
    if (!ok) throw VehicleFileError(where(file, entry.second.Mark()) + "'" + name + "' must be a positive number");
    *keys[k].value = v;
    seen[k] = true;
  }
  for (std::size_t k = 0; k < std::size(keys); ++k)
    if (keys[k].required && !seen[k])
      throw VehicleFileError(where(file, root.Mark()) + "missing key '" + keys[k].name + "'");
  return p;
}

VehicleParams load_vehicle_yaml(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw VehicleFileError(file + ":0: error: cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_vehicle_yaml(buffer.str(), file);
}

VehicleParams vehicle_from_option(const std::string& preset_or_file) {
  for (const std::string& n : vehicle_preset_names())
    if (n == preset_or_file) return vehicle_preset(n);
  if (preset_or_file.find('.') == std::string::npos && preset_or_file.find('/') == std::string::npos)
    return vehicle_preset(preset_or_file);  // names no file: the error lists the presets
  return load_vehicle_yaml(preset_or_file);
}

}  // namespace mpcgen::sim
