// Manifest reading for the uncondensed dump, and the footprint measurements.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mpcbench/bench_driver.h"

#ifndef MPCBENCH_GENERATED_DIR
#define MPCBENCH_GENERATED_DIR "generated"
#endif
#ifndef MPCBENCH_CXX_COMPILER
#define MPCBENCH_CXX_COMPILER "c++"
#endif
#ifndef MPCBENCH_CXX_FLAGS_BUILD
#define MPCBENCH_CXX_FLAGS_BUILD "-O3 -DNDEBUG"
#endif

namespace mpcbench {

std::string generated_dir() {
  if (const char* env = std::getenv("MPCBENCH_GENERATED_DIR")) return env;
  return MPCBENCH_GENERATED_DIR;
}

std::string manifest_block(const std::string& variant) {
  const std::string path = generated_dir() + "/" + variant + "/" + variant + ".json";
  std::ifstream in(path);
  if (!in) return "# manifest not found: " + path + "\n";
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    return "# manifest unreadable: " + path + ": " + e.what() + "\n";
  }
  std::ostringstream out;
  auto row = [&out](const std::string& label, const nlohmann::json& values) {
    out << label;
    for (const auto& v : values) out << ' ' << format_number(v.get<double>());
    out << '\n';
  };
  try {
    out << "manifest " << path << "\n";
    for (const char* w : {"Q", "R", "P"})
      for (const auto& r : j.at("cost").at(w).at("matrix")) row(w, r);
    const auto& q = j.at("qp_layout");
    row("input_lower", q.at("input_box_lower"));
    row("input_upper", q.at("input_box_upper"));
    for (const auto& r : q.at("input_rows"))
      out << "input_row " << r.at("kind").get<std::string>() << ' ' << r.at("input").get<std::string>() << ' '
          << format_number(r.at("lower").get<double>()) << ' ' << format_number(r.at("upper").get<double>()) << ' '
          << r.at("slack").get<int>() << '\n';
    for (const auto& r : q.at("state_rows"))
      out << "state_row " << r.at("kind").get<std::string>() << ' ' << r.at("state").get<std::string>() << ' '
          << format_number(r.at("lower").get<double>()) << ' ' << format_number(r.at("upper").get<double>()) << ' '
          << r.at("slack").get<int>() << '\n';
    for (const auto& s : q.at("slacks"))
      out << "slack " << s.at("set").get<std::string>() << ' ' << format_number(s.at("linear_weight").get<double>())
          << ' ' << format_number(s.at("quadratic_weight").get<double>()) << '\n';
  } catch (const std::exception& e) {
    out << "# manifest incomplete: " << e.what() << "\n";
  }
  return out.str();
}

namespace {

std::string run_command(const std::string& command) {
  std::string output;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[4096];
    std::size_t got;
    while ((got = std::fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, got);
    pclose(p);
  }
  return output;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

Footprint measure_footprint(const VariantBench& bench, bool measure_compile) {
  Footprint fp;
  fp.workspace_bytes = bench.workspace_bytes();
  const VariantFootprintPaths paths = footprint_paths(bench.name());
  if (!paths.library.empty()) {
    // `size -A` on the archive: one section table per member; sum every .text* section.
    std::istringstream lines(run_command("size -A " + quote(paths.library) + " 2>/dev/null"));
    std::string line;
    long text = 0;
    bool any = false;
    while (std::getline(lines, line)) {
      std::istringstream f(line);
      std::string section;
      long bytes = 0;
      if (f >> section >> bytes && section.rfind(".text", 0) == 0) {
        text += bytes;
        any = true;
      }
    }
    if (any) fp.text_bytes = text;
  }
  if (!paths.su_file.empty()) {
    // GCC -fstack-usage lines: "file:line:col:signature<TAB>bytes<TAB>qualifier".
    std::ifstream su(paths.su_file);
    std::string line;
    while (std::getline(su, line)) {
      const auto tab = line.find('\t');
      if (tab == std::string::npos) continue;
      const auto tab2 = line.find('\t', tab + 1);
      const long bytes = std::atol(line.c_str() + tab + 1);
      const std::string qualifier = tab2 == std::string::npos ? "" : line.substr(tab2 + 1);
      const std::string signature = line.substr(0, tab);
      fp.stack_max_bytes = std::max(fp.stack_max_bytes, bytes);
      fp.stack_total_bytes = std::max(0L, fp.stack_total_bytes) + bytes;
      if (signature.find("::solve(") != std::string::npos && signature.find("::qp::") == std::string::npos) {
        fp.stack_solve_bytes = bytes;
        fp.stack_qualifier = qualifier;
      }
    }
  }
  if (measure_compile && !paths.source.empty()) {
    const std::string object = "/tmp/mpcbench_compile_" + bench.name() + ".o";
    const std::string command = std::string(MPCBENCH_CXX_COMPILER) + " " + MPCBENCH_CXX_FLAGS_BUILD +
                                " -std=c++17 -fno-exceptions -fno-rtti -I" + quote(paths.include_dir) + " -c " +
                                quote(paths.source) + " -o " + quote(object) + " 2>/dev/null";
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = std::system(command.c_str());
    const auto t1 = std::chrono::steady_clock::now();
    if (rc == 0) fp.compile_seconds = std::chrono::duration<double>(t1 - t0).count();
    std::remove(object.c_str());
  }
  return fp;
}

}  // namespace mpcbench
