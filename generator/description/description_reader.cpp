#include "description/description_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "description/smallest_eigenvalue.h"
#include "description/yaml_access.h"

namespace mpcgen {
namespace {

using namespace yaml_access;

const std::set<std::string>& reserved_words() {
  // C++ keywords and names the expression language or the emitted code already uses.
  static const std::set<std::string> words = {
      "alignas", "alignof", "and", "asm", "auto", "bool", "break", "case", "catch", "char",
      "class", "const", "constexpr", "continue", "default", "delete", "do", "double", "else",
      "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
      "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "nullptr",
      "operator", "or", "private", "protected", "public", "register", "return", "short",
      "signed", "sizeof", "static", "struct", "switch", "template", "this", "throw", "true",
      "try", "typedef", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
      "while", "xor", "and_eq", "bitand", "bitor", "char8_t", "char16_t", "char32_t", "co_await",
      "co_return", "co_yield", "compl", "concept", "const_cast", "consteval", "constinit",
      "decltype", "dynamic_cast", "not_eq", "or_eq", "reinterpret_cast", "requires",
      "static_assert", "static_cast", "thread_local", "typeid", "wchar_t", "xor_eq", "std",
      "Scalar", "Input", "Settings", "Solution", "Info", "Workspace", "Status", "Traits", "state",
      "RuntimeData", "RuntimeField", "Interval", "InputBoundLimits", "InputRateLimits", "TubeLimits",
      "StateBoundLimits", "SoftPenalty", "InvalidInput",
      "input", "parameter", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh",
      "tanh", "exp", "log", "sqrt", "abs", "pow", "pi"};
  return words;
}

// The families of such macros: M_PI and its kin with a type suffix (M_PIf, M_PI_2f128), FP_*,
// SNAN*, HUGE_VAL_*, and [U]INT*_MAX / _MIN / _C / _WIDTH. String tests rather than a std::regex:
// the regex library was a fifth of this file's compile time.
bool is_upper_or_digit(char c, bool underscore) {
  return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || (underscore && c == '_');
}
bool all_upper_or_digit(const std::string& s, std::size_t from, std::size_t to, bool underscore) {
  for (std::size_t i = from; i < to; ++i) {
    if (!is_upper_or_digit(s[i], underscore)) return false;
  }
  return true;
}
bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }
bool is_standard_macro_family(const std::string& s) {
  if (starts_with(s, "M_")) {
    static const char* const constants[] = {"E", "LOG2E", "LOG10E", "LN2", "LN10", "PI", "PI_2",
                                            "PI_4", "1_PI", "2_PI", "2_SQRTPI", "SQRT2", "SQRT1_2"};
    static const std::set<std::string> suffixes = {"", "f", "l", "f16", "f32", "f64", "f128", "f32x", "f64x", "f128x"};
    for (const char* constant : constants) {
      const std::string name = std::string("M_") + constant;
      if (starts_with(s, name) && suffixes.count(s.substr(name.size())) != 0) return true;
    }
    return false;
  }
  if (starts_with(s, "FP_")) return s.size() > 3 && all_upper_or_digit(s, 3, s.size(), true);
  if (starts_with(s, "SNAN")) return all_upper_or_digit(s, 4, s.size(), false);
  if (starts_with(s, "HUGE_VAL_")) return s.size() > 9 && all_upper_or_digit(s, 9, s.size(), false);
  const std::size_t start = starts_with(s, "U") ? 1 : 0;
  if (!starts_with(s.substr(start), "INT")) return false;
  for (const std::string suffix : {"_MAX", "_MIN", "_C", "_WIDTH"}) {
    if (s.size() >= start + 3 + suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        all_upper_or_digit(s, start + 3, s.size() - suffix.size(), true)) {
      return true;
    }
  }
  return false;
}

// Macros of the headers the emitted code includes (<cmath>, <cstdint>, <cstddef>, as in C and
// POSIX/glibc): a state or constant of that name would be macro-expanded in the emitted code.
bool is_standard_macro(const std::string& s) {
  static const std::set<std::string> macros = {
      "NULL", "NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "MATH_ERRNO",
      "MATH_ERREXCEPT", "math_errhandling", "MAXFLOAT", "offsetof", "errno", "assert", "EOF",
      "EXIT_SUCCESS", "EXIT_FAILURE", "RAND_MAX", "MB_CUR_MAX", "SIZE_MAX", "SIZE_WIDTH",
      "PTRDIFF_MAX", "PTRDIFF_MIN", "PTRDIFF_WIDTH", "WCHAR_MAX", "WCHAR_MIN", "WCHAR_WIDTH",
      "WINT_MAX", "WINT_MIN", "WINT_WIDTH", "SIG_ATOMIC_MAX", "SIG_ATOMIC_MIN",
      "SIG_ATOMIC_WIDTH", "BIG_ENDIAN", "LITTLE_ENDIAN", "PDP_ENDIAN", "BYTE_ORDER", "alloca"};
  return macros.count(s) != 0 || is_standard_macro_family(s);
}

double largest_magnitude(const std::vector<double>& values) {
  double largest = 0;
  for (double v : values) largest = std::max(largest, std::fabs(v));
  return largest;
}

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// yaml-cpp's messages are terse ("end of map not found"); say what usually causes them.
std::string yaml_hint(const std::string& text, int line, const std::string& message) {
  std::istringstream lines(text);
  std::string current;
  for (int i = 0; i <= line && std::getline(lines, current); ++i) {
  }
  const std::string indent = current.substr(0, current.find_first_not_of(" \t"));
  if (indent.find('\t') != std::string::npos) return " (this line is indented with a tab; YAML allows only spaces)";
  if (message == "end of map not found") return " (is this line indented differently from the keys above it?)";
  if (message == "end of sequence flow not found") return " (a '[' above is not closed by ']')";
  if (message == "end of map flow not found") return " (a '{' above is not closed by '}')";
  return "";
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  if (s[0] == '_' || s.find("__") != std::string::npos) return false;  // reserved in C++
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

void check_identifier(const std::string& name, const SourceLocation& where, const std::string& what) {
  if (!is_identifier(name)) {
    throw DescriptionError(where, "expected " + what + " to be an identifier (letters, digits, "
                                  "single underscores, not starting with a digit or '_'), got '" +
                                      name + "'");
  }
  if (reserved_words().count(name)) {
    throw DescriptionError(where, "'" + name + "' is a reserved word and cannot be used as " + what +
                                      "; choose another name");
  }
  if (is_standard_macro(name)) {
    throw DescriptionError(where, "'" + name + "' is a macro of the C/C++ standard headers the emitted "
                                  "code includes and cannot be used as " + what + "; choose another name");
  }
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  Description read(const YAML::Node& root) {
    Description d;
    d.file = file_;
    d.file_name = file_.substr(file_.find_last_of('/') == std::string::npos ? 0 : file_.find_last_of('/') + 1);
    if (!root || root.IsNull()) throw DescriptionError({file_, 1, 1}, "the description is empty; expected a mapping with 'name', 'model', 'horizon', 'cost'");
    const Mapping top(file_, root, "",
                      {"name", "description", "model", "horizon", "cost", "constraints", "solver"});
    const YAML::Node name = top.require("name");
    d.name = scalar(file_, name, "name");
    check_identifier(d.name, text_location_of(file_, name), "'name'");
    if (top.has("description")) d.summary = scalar(file_, top.get("description"), "description");
    read_model(top.require("model"), d.model);
    read_horizon(top.require("horizon"), d);
    read_cost(top.require("cost"), d);
    if (top.has("constraints")) read_constraints(top.get("constraints"), d);
    if (top.has("solver")) read_solver(top.get("solver"), d);
    return d;
  }

 private:
  std::string file_;
  std::map<std::string, SourceLocation> names_;  // every declared name, for duplicate checks

  std::vector<std::string> read_names(const YAML::Node& node, const std::string& what) {
    std::vector<std::string> names;
    for (const auto& item : sequence(file_, node, what)) {
      const std::string name = scalar(file_, item, what);
      const SourceLocation where = text_location_of(file_, item);
      check_identifier(name, where, "a name in '" + what + "'");
      declare(name, where);
      names.push_back(name);
    }
    return names;
  }

  void declare(const std::string& name, const SourceLocation& where) {
    const auto [it, inserted] = names_.emplace(name, where);
    if (!inserted) {
      throw DescriptionError(where, "duplicate name '" + name + "' (first declared at line " +
                                        std::to_string(it->second.line) + ")");
    }
  }

  void read_model(const YAML::Node& node, Model& m) {
    const Mapping model(file_, node, "model",
                        {"type", "states", "inputs", "parameters", "constants", "dynamics",
                         "discretization", "Ts"});
    if (model.has("type")) {
      const std::string type = scalar(file_, model.get("type"), "model.type");
      if (type == "nonlinear") m.type = ModelType::kNonlinear;
      else if (type == "linear") m.type = ModelType::kLinear;
      else throw DescriptionError(text_location_of(file_, model.get("type")),
                                  "expected 'model.type' to be 'nonlinear' or 'linear', got '" + type + "'");
    }
    m.states = read_names(model.require("states"), "model.states");
    if (m.states.empty()) throw DescriptionError(location_of(file_, model.get("states")), "'model.states' must name at least one state");
    m.inputs = read_names(model.require("inputs"), "model.inputs");
    if (m.inputs.empty()) throw DescriptionError(location_of(file_, model.get("inputs")), "'model.inputs' must name at least one input");
    if (model.has("parameters")) m.parameters = read_names(model.get("parameters"), "model.parameters");
    if (model.has("constants")) {
      for (const auto& entry : entries(file_, model.get("constants"), "model.constants")) {
        check_identifier(entry.key, entry.key_where, "a constant name");
        declare(entry.key, entry.key_where);
        m.constants.push_back({entry.key, quantity(file_, entry.value, "model.constants." + entry.key),
                               scalar(file_, entry.value, entry.key), entry.key_where});
      }
    }
    const YAML::Node ts = model.require("Ts");
    m.sampling_time = quantity(file_, ts, "model.Ts", "s",
                               "to be a time (a plain number of seconds, or with the unit s or ms)");
    if (!(m.sampling_time > 0)) throw DescriptionError(text_location_of(file_, ts), "expected 'model.Ts' to be a positive sampling time, got '" + ts.Scalar() + "'");

    if (m.type == ModelType::kLinear) {
      for (const char* key : {"dynamics", "discretization"}) {
        if (model.has(key)) {
          throw DescriptionError(model.key_location(key),
                                 std::string("'model.") + key + "' does not apply to a linear model: its A_i, B_i, c_i are given at solve time");
        }
      }
      return;
    }
    const YAML::Node dynamics = model.require("dynamics");
    std::vector<DynamicsEquation> equations(m.states.size());
    for (const auto& entry : entries(file_, dynamics, "model.dynamics")) {
      const auto it = std::find(m.states.begin(), m.states.end(), entry.key);
      if (it == m.states.end()) {
        const std::string hint = closest_match(entry.key, m.states);
        throw DescriptionError(entry.key_where, "'" + entry.key + "' in 'model.dynamics' is not a state" +
                                                    (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                                    "; states are: " + join(m.states));
      }
      const int index = static_cast<int>(it - m.states.begin());
      std::string text;
      if (entry.value.IsScalar()) text = entry.value.Scalar();
      if (text.empty()) {
        throw DescriptionError(location_of(file_, entry.value),
                               "expected an expression for d(" + entry.key + ")/dt");
      }
      equations[static_cast<std::size_t>(index)] = {index, text, text_location_of(file_, entry.value)};
    }
    for (std::size_t i = 0; i < equations.size(); ++i) {
      if (equations[i].state < 0) {
        throw DescriptionError(model.key_location("dynamics"),
                               "state '" + m.states[i] + "' has no dynamics; add '" + m.states[i] +
                                   ": <expression for d(" + m.states[i] + ")/dt>' to 'model.dynamics'");
      }
    }
    m.dynamics = equations;
    if (model.has("discretization")) {
      const YAML::Node node = model.get("discretization");
      const std::string method = scalar(file_, node, "model.discretization");
      if (method == "euler") m.discretization = Discretization::kEuler;
      else if (method == "rk4") m.discretization = Discretization::kRk4;
      else throw DescriptionError(text_location_of(file_, node),
                                  "expected 'model.discretization' to be 'euler' or 'rk4', got '" + method + "'");
    }
  }

  void read_horizon(const YAML::Node& node, Description& d) {
    const Mapping horizon(file_, node, "horizon", {"prediction", "control", "blocks", "stage_durations"});
    const YAML::Node hp = horizon.require("prediction");
    const long prediction = integer(file_, hp, "horizon.prediction");
    if (prediction < 1 || prediction > 500) {
      throw DescriptionError(text_location_of(file_, hp),
                             "expected 'horizon.prediction' between 1 and 500, got " + std::to_string(prediction));
    }
    d.horizon = static_cast<int>(prediction);
    d.control_horizon = d.horizon;
    if (horizon.has("control")) {
      const YAML::Node hc = horizon.get("control");
      const long control = integer(file_, hc, "horizon.control");
      if (control < 1 || control > prediction) {
        throw DescriptionError(text_location_of(file_, hc),
                               "expected 'horizon.control' between 1 and the prediction horizon " +
                                   std::to_string(prediction) + ", got " + std::to_string(control));
      }
      d.control_horizon = static_cast<int>(control);
    }
    if (horizon.has("blocks")) {
      if (horizon.has("control")) {
        throw DescriptionError(horizon.key_location("blocks"),
                               "'horizon.blocks' and 'horizon.control' together: the blocks already say which inputs "
                               "are optimised (control: Hc is blocks of 1, ..., 1, Hp - Hc + 1); give one of them");
      }
      read_blocks(horizon.get("blocks"), d);
    }
    if (horizon.has("stage_durations")) read_stage_durations(horizon.get("stage_durations"), d);
  }

  // [n_0, n_1, ...]: move blocking, one optimised input held over n_b consecutive stages; the
  // counts cover the prediction horizon exactly.
  void read_blocks(const YAML::Node& node, Description& d) {
    const std::string what = "horizon.blocks";
    std::vector<int> blocks;
    long covered = 0;
    for (const YAML::Node& item : sequence(file_, node, what)) {
      const long count = integer(file_, item, what + " entry");
      if (count < 1 || count > d.horizon) {
        throw DescriptionError(text_location_of(file_, item),
                               "expected each '" + what + "' entry to be a number of stages between 1 and the prediction horizon " +
                                   std::to_string(d.horizon) + ", got " + std::to_string(count));
      }
      covered += count;
      if (covered > d.horizon) {
        throw DescriptionError(text_location_of(file_, item),
                               "'" + what + "' covers more than the " + std::to_string(d.horizon) +
                                   " stages of 'horizon.prediction'");
      }
      blocks.push_back(static_cast<int>(count));
    }
    if (covered != d.horizon) {
      throw DescriptionError(location_of(file_, node),
                             "'" + what + "' covers " + std::to_string(covered) + " stages; expected all " +
                                 std::to_string(d.horizon) + " of 'horizon.prediction'");
    }
    d.blocks = blocks;
    d.control_horizon = static_cast<int>(blocks.size());
  }

  // [{stages: N, duration: T}, ...]: consecutive blocks of stages, covering the prediction
  // horizon, so that a horizon of few stages can look far ahead (short stages first, longer later).
  void read_stage_durations(const YAML::Node& node, Description& d) {
    const std::string what = "horizon.stage_durations";
    std::vector<double> durations;
    for (const YAML::Node& item : sequence(file_, node, what)) {
      const Mapping block(file_, item, what + " entry", {"stages", "duration"});
      const YAML::Node count_node = block.require("stages");
      const long count = integer(file_, count_node, what + ".stages");
      if (count < 1 || count > d.horizon) {
        throw DescriptionError(text_location_of(file_, count_node),
                               "expected '" + what + ".stages' between 1 and the prediction horizon " +
                                   std::to_string(d.horizon) + ", got " + std::to_string(count));
      }
      const YAML::Node duration_node = block.require("duration");
      const double duration = quantity(file_, duration_node, what + ".duration", "s", "in seconds");
      if (!(duration > 0) || !std::isfinite(duration) || duration > 3600) {
        throw DescriptionError(text_location_of(file_, duration_node),
                               "expected '" + what + ".duration' to be a positive time of at most an hour, got " +
                                   duration_node.Scalar());
      }
      if (durations.empty() && std::fabs(duration - d.model.sampling_time) > 1e-12 * d.model.sampling_time) {
        throw DescriptionError(text_location_of(file_, duration_node),
                               "the first stage must last one sampling period (model.Ts = " +
                                   short_number(d.model.sampling_time) + " s), got " + duration_node.Scalar() +
                                   ": u_0 is applied for one period and the warm start shifts by one");
      }
      if (static_cast<long>(durations.size()) + count > d.horizon) {
        throw DescriptionError(text_location_of(file_, count_node),
                               "'" + what + "' covers more than the " + std::to_string(d.horizon) +
                                   " stages of 'horizon.prediction'");
      }
      durations.insert(durations.end(), static_cast<std::size_t>(count), duration);
    }
    if (static_cast<int>(durations.size()) != d.horizon) {
      throw DescriptionError(location_of(file_, node),
                             "'" + what + "' covers " + std::to_string(durations.size()) + " stages; expected all " +
                                 std::to_string(d.horizon) + " of 'horizon.prediction'");
    }
    d.stage_durations = durations;
  }

  static RuntimeKind runtime_kind(const std::string& file, const YAML::Node& node, const std::string& what, bool stage_allowed) {
    const std::string value = scalar(file, node, what);
    if (value == "horizon") return RuntimeKind::kHorizon;
    if (value == "stage" && stage_allowed) return RuntimeKind::kStage;
    throw DescriptionError(text_location_of(file, node), "expected '" + what + "' to be 'horizon'" +
                                                             std::string(stage_allowed ? " or 'stage'" : "") + ", got '" + value + "'" +
                                                             (value == "stage" ? (what.rfind("cost.P", 0) == 0 ? " (there is one terminal stage)"
                                                                                                                : " (one penalty per set)")
                                                                               : ""));
  }

  // A weight as written (a list of diagonal entries or a matrix), or { default: <that>, runtime:
  // horizon | stage } for a weight given at solve time with that default.
  WeightMatrix read_weight(const YAML::Node& node, const std::string& what, int size, bool definite, bool stage_allowed = true) {
    if (node.IsMap()) {
      const Mapping runtime(file_, node, what, {"default", "runtime"});
      WeightMatrix w = read_weight(runtime.require("default"), what + ".default", size, definite);
      w.runtime = runtime_kind(file_, runtime.require("runtime"), what + ".runtime", stage_allowed);
      return w;
    }
    WeightMatrix w;
    w.size = size;
    w.values.assign(static_cast<std::size_t>(size * size), 0.0);
    const auto rows = sequence(file_, node, what);
    if (static_cast<int>(rows.size()) != size) {
      throw DescriptionError(location_of(file_, node),
                             "expected '" + what + "' to have " + std::to_string(size) +
                                 (size == 1 ? " entry" : " entries") + " (one per " +
                                 (what.rfind("cost.R", 0) == 0 || what.rfind("cost.S", 0) == 0 ? "input" : "state") +
                                 "), got " + std::to_string(rows.size()));
    }
    w.diagonal = !rows.empty() && rows[0].IsScalar();
    for (int r = 0; r < size; ++r) {
      const YAML::Node& row = rows[static_cast<std::size_t>(r)];
      if (w.diagonal) {
        const double value = number(file_, row, what);
        if (value < 0 || (definite && value <= 0)) {
          throw DescriptionError(text_location_of(file_, row),
                                 "expected '" + what + "' entries to be " + (definite ? "positive" : "non-negative") +
                                     ", got " + row.Scalar());
        }
        w.values[static_cast<std::size_t>(r * size + r)] = value;
        continue;
      }
      const auto cols = sequence(file_, row, what + " row");
      if (static_cast<int>(cols.size()) != size) {
        throw DescriptionError(location_of(file_, row), "expected each row of '" + what + "' to have " +
                                                            std::to_string(size) + " entries, got " +
                                                            std::to_string(cols.size()));
      }
      for (int c = 0; c < size; ++c) w.values[static_cast<std::size_t>(r * size + c)] = number(file_, cols[static_cast<std::size_t>(c)], what);
    }
    if (!w.diagonal) {
      const double largest = largest_magnitude(w.values);
      for (int r = 0; r < size; ++r) {
        for (int c = r + 1; c < size; ++c) {
          const double upper = w.values[static_cast<std::size_t>(r * size + c)];
          const double lower = w.values[static_cast<std::size_t>(c * size + r)];
          if (std::fabs(upper - lower) > 1e-12 * (1 + largest)) {
            throw DescriptionError(location_of(file_, node), "expected '" + what + "' to be symmetric");
          }
        }
      }
      const double smallest = smallest_eigenvalue(w.values, size);
      const double scale = 1e-12 * (1 + largest);
      if (smallest < -scale || (definite && smallest <= scale)) {
        throw DescriptionError(location_of(file_, node), "expected '" + what + "' to be positive " +
                                                             (definite ? "definite" : "semidefinite") +
                                                             "; its smallest eigenvalue is " + short_number(smallest));
      }
    }
    return w;
  }

  // Singular to the same relative threshold read_weight uses for definiteness.
  static bool is_singular(const WeightMatrix& w) {
    return smallest_eigenvalue(w.values, w.size) <= 1e-12 * (1 + largest_magnitude(w.values));
  }

  void read_cost(const YAML::Node& node, Description& d) {
    const Mapping cost(file_, node, "cost", {"Q", "R", "P", "S", "S_first_step", "terminal_riccati"});
    const int nx = static_cast<int>(d.model.states.size());
    d.Q = read_weight(cost.require("Q"), "cost.Q", nx, false);
    // R may be semidefinite (R = 0 for a tracker without input weight): the emitted solver then
    // regularises the QP (docs/problem-format.md, "A semidefinite R").
    d.R = read_weight(cost.require("R"), "cost.R", static_cast<int>(d.model.inputs.size()), false);
    d.R_singular = is_singular(d.R);
    if (cost.has("P")) {
      d.P = read_weight(cost.get("P"), "cost.P", nx, false, false);  // one terminal stage: 'runtime: stage' means nothing
    } else {
      d.P = d.Q;
      d.P.runtime = RuntimeKind::kLiteral;  // a run-time Q does not make the terminal weight run-time
    }
    if (cost.has("terminal_riccati")) {
      const Mapping riccati(file_, cost.get("terminal_riccati"), "cost.terminal_riccati", {"stages"});
      const YAML::Node stages = riccati.require("stages");
      const long n = integer(file_, stages, "cost.terminal_riccati.stages");
      if (n < 1 || n > 1000) {
        throw DescriptionError(text_location_of(file_, stages),
                               "expected 'cost.terminal_riccati.stages' between 1 and 1000, got " + std::to_string(n));
      }
      d.terminal_riccati_stages = static_cast<int>(n);
    }
    if (cost.has("S")) d.S = read_weight(cost.get("S"), "cost.S", static_cast<int>(d.model.inputs.size()), false);
    if (cost.has("S_first_step")) {
      if (!cost.has("S")) throw DescriptionError(cost.key_location("S_first_step"), "'cost.S_first_step' needs an input-change weight 'cost.S'");
      d.S_first_step = read_first_step(cost.get("S_first_step"), "cost.S_first_step", false);
    }
  }

  FirstStep read_first_step(const YAML::Node& node, const std::string& what, bool soft_allowed) {
    const std::string value = scalar(file_, node, what);
    if (value == "applied") return FirstStep::kApplied;
    if (value == "free") return FirstStep::kFree;
    if (value == "soft" && soft_allowed) return FirstStep::kSoft;
    throw DescriptionError(text_location_of(file_, node), "expected '" + what + "' to be 'applied' or 'free'" +
                                                              std::string(soft_allowed ? " or 'soft'" : "") + ", got '" + value + "'");
  }

  int index_of(const std::vector<std::string>& names, const KeyValue& entry, const std::string& kind,
               const std::string& what) {
    const auto it = std::find(names.begin(), names.end(), entry.key);
    if (it == names.end()) {
      const std::string hint = closest_match(entry.key, names);
      throw DescriptionError(entry.key_where, "'" + entry.key + "' in '" + what + "' is not " + kind +
                                                  (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                                  "; expected one of: " + join(names));
    }
    return static_cast<int>(it - names.begin());
  }

  std::pair<double, double> read_interval(const YAML::Node& node, const std::string& what) {
    const auto pair = sequence(file_, node, what);
    if (pair.size() != 2) {
      throw DescriptionError(location_of(file_, node), "expected '" + what + "' to be [lower, upper], got " +
                                                           std::to_string(pair.size()) + " entries");
    }
    const double lower = quantity(file_, pair[0], what);
    const double upper = quantity(file_, pair[1], what);
    if (lower > upper) {
      throw DescriptionError(location_of(file_, node), "lower bound above upper bound in '" + what + "' (" +
                                                           pair[0].Scalar() + " > " + pair[1].Scalar() + ")");
    }
    return {lower, upper};
  }

  std::optional<SoftPenalty> read_soft(const Mapping& set, const std::string& what, const std::string& key = "soft",
                                       bool* soft_runtime = nullptr) {
    bool ignored = false;
    if (soft_runtime == nullptr) soft_runtime = &ignored;
    if (!set.has(key)) return std::nullopt;
    const std::string soft_what = what + "." + key;
    const Mapping soft(file_, set.get(key), soft_what, {"weight", "quadratic_weight", "slack", "runtime"});
    SoftPenalty penalty;
    if (soft.has("runtime")) {
      if (key != "soft") throw DescriptionError(soft.key_location("runtime"), "'" + soft_what + "' takes no 'runtime' (its penalty stays literal)");
      *soft_runtime = runtime_kind(file_, soft.get("runtime"), soft_what + ".runtime", false) != RuntimeKind::kLiteral;
    }
    const YAML::Node weight = soft.require("weight");
    penalty.linear_weight = number(file_, weight, soft_what + ".weight");
    if (!(penalty.linear_weight > 0)) throw DescriptionError(text_location_of(file_, weight), "expected '" + soft_what + ".weight' to be positive");
    if (soft.has("slack")) {
      const YAML::Node slack = soft.get("slack");
      const std::string value = slack.IsScalar() ? slack.Scalar() : std::string();
      if (value != "per_row" && value != "shared") {
        throw DescriptionError(text_location_of(file_, slack), "expected '" + soft_what + ".slack' to be 'per_row' or 'shared', got '" + value + "'");
      }
      penalty.shared = value == "shared";
    }
    // A shared slack is a QP variable and needs a curvature; a per-row penalty lives in the dual.
    penalty.quadratic_weight = penalty.shared ? 1.0 : 0.0;
    if (soft.has("quadratic_weight")) {
      const YAML::Node q = soft.get("quadratic_weight");
      penalty.quadratic_weight = number(file_, q, soft_what + ".quadratic_weight");
      if (!(penalty.quadratic_weight > 0)) throw DescriptionError(text_location_of(file_, q), "expected '" + soft_what + ".quadratic_weight' to be positive (it keeps the QP strictly convex)");
      if (!penalty.shared) {
        throw DescriptionError(text_location_of(file_, q), "'" + soft_what + ".quadratic_weight' needs '" + soft_what +
                                                               ".slack: shared': a per-row penalty (the default) is exact L1 only");
      }
    }
    return penalty;
  }

  void read_constraints(const YAML::Node& node, Description& d) {
    const Mapping constraints(file_, node, "constraints",
                              {"input_bounds", "input_rates", "tube", "state_bounds", "general", "terminal_bounds",
                               "terminal_general", "terminal_equality"});
    const Model& m = d.model;
    Constraints& c = d.constraints;
    if (constraints.has("input_bounds")) {
      const std::string what = "constraints.input_bounds";
      const Mapping set(file_, constraints.get("input_bounds"), what, {"limits", "soft", "runtime"});
      for (const auto& e : entries(file_, set.require("limits"), what + ".limits")) {
        const int input = index_of(m.inputs, e, "an input", what + ".limits");
        const auto [lower, upper] = read_interval(e.value, what + ".limits." + e.key);
        c.input_bounds.limits.push_back({input, lower, upper});
      }
      c.input_bounds.soft = read_soft(set, what, "soft", &c.input_bounds.soft_runtime);
      if (set.has("runtime")) c.input_bounds.runtime = runtime_kind(file_, set.get("runtime"), what + ".runtime", true);
    }
    if (constraints.has("input_rates")) {
      const std::string what = "constraints.input_rates";
      const Mapping set(file_, constraints.get("input_rates"), what, {"limits", "per", "soft", "first_step", "first_step_soft", "runtime"});
      double scale = m.sampling_time;  // limits are per second unless said otherwise
      if (set.has("per")) {
        const std::string per = scalar(file_, set.get("per"), what + ".per");
        if (per == "step") scale = 1.0;
        else if (per != "second") throw DescriptionError(text_location_of(file_, set.get("per")), "expected '" + what + ".per' to be 'second' or 'step', got '" + per + "'");
      }
      for (const auto& e : entries(file_, set.require("limits"), what + ".limits")) {
        const int input = index_of(m.inputs, e, "an input", what + ".limits");
        const double limit = quantity(file_, e.value, what + ".limits." + e.key);
        if (!(limit > 0)) throw DescriptionError(text_location_of(file_, e.value), "expected the rate limit of '" + e.key + "' to be positive, got '" + e.value.Scalar() + "'");
        c.input_rates.limits.push_back({input, limit * scale, limit});
        c.rate_unit = scale;
      }
      c.input_rates.soft = read_soft(set, what, "soft", &c.input_rates.soft_runtime);
      if (set.has("runtime")) c.input_rates.runtime = runtime_kind(file_, set.get("runtime"), what + ".runtime", true);
      if (set.has("first_step")) c.rate_first_step = read_first_step(set.get("first_step"), what + ".first_step", true);
      c.rate_first_step_soft = read_soft(set, what, "first_step_soft");
      if (c.rate_first_step == FirstStep::kSoft && !c.rate_first_step_soft) {
        throw DescriptionError(set.key_location("first_step"), "'" + what + ".first_step: soft' needs its penalty in '" + what +
                                                                   ".first_step_soft: { weight: ... }'");
      }
      if (c.rate_first_step != FirstStep::kSoft && c.rate_first_step_soft) {
        throw DescriptionError(set.key_location("first_step_soft"), "'" + what + ".first_step_soft' applies only with '" + what +
                                                                        ".first_step: soft'");
      }
    }
    if (constraints.has("tube")) {
      const std::string what = "constraints.tube";
      const Mapping set(file_, constraints.get("tube"), what, {"limits", "soft", "runtime"});
      for (const auto& e : entries(file_, set.require("limits"), what + ".limits")) {
        const int state = index_of(m.states, e, "a state", what + ".limits");
        const double epsilon = quantity(file_, e.value, what + ".limits." + e.key);
        if (!(epsilon > 0)) throw DescriptionError(text_location_of(file_, e.value), "expected the tube half-width of '" + e.key + "' to be positive, got '" + e.value.Scalar() + "'");
        c.tube.limits.push_back({state, epsilon});
      }
      c.tube.soft = read_soft(set, what, "soft", &c.tube.soft_runtime);
      if (set.has("runtime")) c.tube.runtime = runtime_kind(file_, set.get("runtime"), what + ".runtime", true);
    }
    if (constraints.has("state_bounds")) {
      c.state_bounds = read_state_bounds(constraints.get("state_bounds"), "constraints.state_bounds", m, true);
    }
    if (constraints.has("general")) c.general = read_general(constraints.get("general"), "constraints.general", m, true);
    if (constraints.has("terminal_bounds")) {
      c.terminal_bounds = read_state_bounds(constraints.get("terminal_bounds"), "constraints.terminal_bounds", m, false);
    }
    if (constraints.has("terminal_general")) {
      c.terminal_general = read_general(constraints.get("terminal_general"), "constraints.terminal_general", m, false);
    }
    if (constraints.has("terminal_equality")) read_terminal_equality(constraints.get("terminal_equality"), m, c.terminal_equality);
  }

  // State bounds on z_1 .. z_Hp (with_runtime: the set may be declared run-time) or on z_Hp alone.
  ConstraintSet<StateBound> read_state_bounds(const YAML::Node& node, const std::string& what, const Model& m,
                                              bool with_runtime) {
    ConstraintSet<StateBound> bounds;
    const Mapping set(file_, node, what,
                      with_runtime ? std::vector<std::string>{"limits", "soft", "runtime"} : std::vector<std::string>{"limits", "soft"});
    for (const auto& e : entries(file_, set.require("limits"), what + ".limits")) {
      const int state = index_of(m.states, e, "a state", what + ".limits");
      const auto [lower, upper] = read_interval(e.value, what + ".limits." + e.key);
      bounds.limits.push_back({state, lower, upper});
    }
    if (with_runtime) {
      bounds.soft = read_soft(set, what, "soft", &bounds.soft_runtime);
      if (set.has("runtime")) bounds.runtime = runtime_kind(file_, set.get("runtime"), what + ".runtime", true);
    } else {
      bounds.soft = read_soft(set, what);
    }
    return bounds;
  }

  // A list of distinct state or input names, as ascending indices.
  std::vector<int> read_index_list(const YAML::Node& node, const std::vector<std::string>& names, const std::string& kind,
                                   const std::string& what) {
    std::vector<int> indices;
    for (const auto& item : sequence(file_, node, what)) {
      const KeyValue entry{scalar(file_, item, what), text_location_of(file_, item), item};
      const int index = index_of(names, entry, kind, what);
      if (std::find(indices.begin(), indices.end(), index) != indices.end()) {
        throw DescriptionError(entry.key_where, "'" + entry.key + "' appears twice in '" + what + "'");
      }
      indices.push_back(index);
    }
    std::sort(indices.begin(), indices.end());
    return indices;
  }

  // rows: { <row name>: { states: [...], inputs: [...], lower: q, upper: q } }, soft: {...}
  GeneralConstraints read_general(const YAML::Node& node, const std::string& what, const Model& m, bool inputs_allowed) {
    GeneralConstraints g;
    const Mapping set(file_, node, what, {"rows", "soft"});
    const YAML::Node rows = set.require("rows");
    for (const auto& e : entries(file_, rows, what + ".rows")) {
      check_identifier(e.key, e.key_where, "a row name in '" + what + ".rows'");
      const std::string row_what = what + ".rows." + e.key;
      const Mapping row(file_, e.value, row_what, {"states", "inputs", "lower", "upper"});
      GeneralRow r;
      r.name = e.key;
      r.where = e.key_where;
      if (row.has("states")) r.states = read_index_list(row.get("states"), m.states, "a state", row_what + ".states");
      if (row.has("inputs")) {
        if (!inputs_allowed) {
          throw DescriptionError(row.key_location("inputs"), "'" + row_what + ".inputs': a terminal row constrains z_Hp only "
                                                             "(there is no input u_Hp); use 'constraints.general' for rows with inputs");
        }
        r.inputs = read_index_list(row.get("inputs"), m.inputs, "an input", row_what + ".inputs");
      }
      if (r.states.empty() && r.inputs.empty()) {
        throw DescriptionError(e.key_where, "row '" + e.key + "' in '" + what + ".rows' has no coefficient that may be nonzero; list "
                                            "the states" + std::string(inputs_allowed ? " and inputs" : "") +
                                            " it involves in 'states'" + (inputs_allowed ? " and 'inputs'" : ""));
      }
      if (row.has("lower")) r.lower = quantity(file_, row.get("lower"), row_what + ".lower");
      if (row.has("upper")) r.upper = quantity(file_, row.get("upper"), row_what + ".upper");
      if (r.lower > r.upper) {
        throw DescriptionError(row.key_location("lower"), "lower bound above upper bound in '" + row_what + "' (" +
                                                              row.get("lower").Scalar() + " > " + row.get("upper").Scalar() + ")");
      }
      g.rows.push_back(r);
    }
    if (g.rows.empty()) throw DescriptionError(location_of(file_, rows), "'" + what + ".rows' must have at least one row");
    g.soft = read_soft(set, what);
    return g;
  }

  void read_terminal_equality(const YAML::Node& node, const Model& m, TerminalEquality& eq) {
    const std::string what = "constraints.terminal_equality";
    const Mapping set(file_, node, what, {"states", "target", "soft"});
    const YAML::Node states = set.require("states");
    eq.states = read_index_list(states, m.states, "a state", what + ".states");
    if (eq.states.empty()) throw DescriptionError(location_of(file_, states), "'" + what + ".states' must name at least one state");
    if (set.has("target")) {
      const YAML::Node target = set.get("target");
      const std::string value = scalar(file_, target, what + ".target");
      if (value == "input") eq.to_reference = false;
      else if (value != "reference") {
        throw DescriptionError(text_location_of(file_, target), "expected '" + what + ".target' to be 'reference' (z_Hp = zref_Hp) or "
                                                                "'input' (z_Hp = Input::terminal_target), got '" + value + "'");
      }
    }
    eq.soft = read_soft(set, what);
  }

  void read_solver(const YAML::Node& node, Description& d) {
    SolverOptions& s = d.solver;
    const Mapping solver(file_, node, "solver",
                         {"tolerance", "max_iterations", "warm_start", "steepest_edge", "precision", "linearization",
                          "sqp_iterations", "method"});
    if (solver.has("tolerance")) {
      const YAML::Node n = solver.get("tolerance");
      s.tolerance = number(file_, n, "solver.tolerance");
      if (!(s.tolerance > 0 && s.tolerance < 1)) throw DescriptionError(text_location_of(file_, n), "expected 'solver.tolerance' in (0, 1), got '" + n.Scalar() + "'");
    }
    if (solver.has("max_iterations")) {
      const YAML::Node n = solver.get("max_iterations");
      const long iterations = integer(file_, n, "solver.max_iterations");
      if (iterations < 1 || iterations > 100000) throw DescriptionError(text_location_of(file_, n), "expected 'solver.max_iterations' between 1 and 100000, got '" + n.Scalar() + "'");
      s.max_iterations = static_cast<int>(iterations);
    }
    if (solver.has("warm_start")) read_warm_start(solver.get("warm_start"), d);
    if (solver.has("precision")) {
      const YAML::Node n = solver.get("precision");
      const std::string p = scalar(file_, n, "solver.precision");
      if (p == "double") s.precision = Precision::kDouble;
      else if (p == "float") s.precision = Precision::kFloat;
      else throw DescriptionError(text_location_of(file_, n), "expected 'solver.precision' to be 'double' or 'float', got '" + p + "'");
    }
    read_linearization(solver, d);
    if (solver.has("method")) read_method(solver.get("method"), d);
    check_warm_start(solver, d);
    if (solver.has("steepest_edge")) {
      const YAML::Node n = solver.get("steepest_edge");
      s.steepest_edge = boolean(file_, n, "solver.steepest_edge");
      if (s.steepest_edge && s.method != QpMethod::kCondensedActiveSet)
        throw DescriptionError(text_location_of(file_, n), "'solver.steepest_edge' chooses the condensed active-set method's pricing; 'solver.method: riccati_interior_point' has none");
    }
  }

  // solver.warm_start: true, false, or shifted (true, with the remembered active set moved one
  // stage on). Shifting needs one active set per stage: the stage-wise method, or the condensed
  // method without move blocking (checked in check_warm_start, once method and horizon are known).
  void read_warm_start(const YAML::Node& n, Description& d) {
    const std::string value = scalar(file_, n, "solver.warm_start");
    bool on = false;
    if (value == "shifted") {
      on = true;
      d.solver.shift_warm_start = true;
    } else if (!YAML::convert<bool>::decode(n, on)) {
      throw DescriptionError(text_location_of(file_, n), "expected 'solver.warm_start' to be true, false or shifted, got '" + value + "'");
    }
    d.solver.warm_start = on;
  }

  void check_warm_start(const Mapping& solver, const Description& d) {
    if (!d.solver.shift_warm_start) return;
    const SourceLocation where = text_location_of(file_, solver.get("warm_start"));
    if (d.solver.method == QpMethod::kCondensedActiveSet && !d.blocks.empty()) {
      throw DescriptionError(where, "'solver.warm_start: shifted' needs one input move per stage; with 'horizon.blocks' a control step is not one stage");
    }
  }

  // solver.method: the condensed dense active-set method or the Riccati interior-point method on
  // the stage-wise QP; both take the whole problem class.
  void read_method(const YAML::Node& n, Description& d) {
    const std::string m = scalar(file_, n, "solver.method");
    if (m == "condensed_active_set") d.solver.method = QpMethod::kCondensedActiveSet;
    else if (m == "riccati_interior_point") d.solver.method = QpMethod::kRiccatiInteriorPoint;
    else throw DescriptionError(text_location_of(file_, n), "expected 'solver.method' to be 'condensed_active_set' or 'riccati_interior_point', got '" + m + "'");
  }

  // solver.linearization and solver.sqp_iterations. A linear model's A_i, B_i, c_i come from the
  // caller and do not depend on the point, so neither key means anything for it.
  void read_linearization(const Mapping& solver, Description& d) {
    SolverOptions& s = d.solver;
    const bool linear = d.model.type == ModelType::kLinear;
    if (solver.has("linearization")) {
      const YAML::Node n = solver.get("linearization");
      const std::string l = scalar(file_, n, "solver.linearization");
      if (l == "reference") s.linearization = Linearization::kReference;
      else if (l == "shifted") s.linearization = Linearization::kShifted;
      else throw DescriptionError(text_location_of(file_, n), "expected 'solver.linearization' to be 'reference' or 'shifted', got '" + l + "'");
      if (linear && s.linearization == Linearization::kShifted)
        throw DescriptionError(text_location_of(file_, n), "'solver.linearization: shifted' needs a nonlinear model; a linear model's A_i, B_i, c_i are given at solve time");
    }
    if (solver.has("sqp_iterations")) {
      const YAML::Node n = solver.get("sqp_iterations");
      const long iterations = integer(file_, n, "solver.sqp_iterations");
      if (iterations < 1 || iterations > 100) throw DescriptionError(text_location_of(file_, n), "expected 'solver.sqp_iterations' between 1 and 100, got '" + n.Scalar() + "'");
      if (linear && iterations > 1)
        throw DescriptionError(text_location_of(file_, n), "'solver.sqp_iterations' above 1 needs a nonlinear model; a linear model's QP is solved exactly in one");
      s.sqp_iterations = static_cast<int>(iterations);
    }
  }
};

// Length of the well-formed UTF-8 sequence starting at text[i], or 0 if it is not one
// (overlong forms, surrogates and code points above U+10FFFF are not well formed).
std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) length = 2;
  else if (b0 == 0xE0) { length = 3; low = 0xA0; }
  else if (b0 >= 0xE1 && b0 <= 0xEC) length = 3;
  else if (b0 == 0xED) { length = 3; high = 0x9F; }
  else if (b0 >= 0xEE && b0 <= 0xEF) length = 3;
  else if (b0 == 0xF0) { length = 4; low = 0x90; }
  else if (b0 >= 0xF1 && b0 <= 0xF3) length = 4;
  else if (b0 == 0xF4) { length = 4; high = 0x8F; }
  else return 0;
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  return length;
}

// The emitted banner and the IR manifest (JSON) carry text from the description, so a byte
// that is not UTF-8 is reported here, where it can be located, and not by the JSON writer.
void check_utf8(const std::string& text, const std::string& file) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text[i])));
      throw DescriptionError({file, line, column}, std::string("the description is not valid UTF-8: byte ") + hex +
                                                       " does not start or continue a UTF-8 character");
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
}

}  // namespace

Description read_description_text(const std::string& text, const std::string& file) {
  check_utf8(text, file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw DescriptionError({file, e.mark.line + 1, e.mark.column + 1},
                           "YAML syntax error: " + e.msg + yaml_hint(text, e.mark.line, e.msg));
  }
  return Reader(file).read(root);
}

Description read_description_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DescriptionError({path, 0, 0}, "cannot open the description file");
  std::ostringstream text;
  text << in.rdbuf();
  return read_description_text(text.str(), path);
}

}  // namespace mpcgen
