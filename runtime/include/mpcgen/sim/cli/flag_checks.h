#pragma once
// Flag checks shared by the runtime's tools (mpcsim, mpcbench, mpcnmpc): numbers finite and within a range,
// names that are not empty, and flags that the chosen mode would ignore.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>

namespace mpcgen::sim::cli {

// Accepts a number in [lowest, highest] (strictly above `lowest` when `lowest_excluded`). CLI::Range
// lets NaN through, and a NaN or negative time limit used to be turned into a step count by an
// overflowing float-to-integer cast.
inline CLI::Validator finite_within(double lowest, double highest, bool lowest_excluded = false) {
  const std::string range = std::string(lowest_excluded ? "(" : "[") + CLI::detail::to_string(lowest) + ", " +
                            CLI::detail::to_string(highest) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v < lowest || v > highest || (lowest_excluded && v == lowest)) return "'" + text + "' is outside " + range;
        return "";
      },
      "finite, in " + range);
}

// Rejects an empty value of a file, folder or field option: `--log ''` used to be read as "no log"
// and the run went on without it, and an empty output name failed only after the work, in a
// file-system message that named no flag.
// (No description: --help would show "TEXT:non-empty" beside every such flag.)
inline CLI::Validator non_empty(const std::string& what) {
  return CLI::Validator([=](std::string& text) -> std::string { return text.empty() ? "'' is not " + what : ""; }, "");
}

// "--flag does not apply to MODE" for a flag given on the command line that `reads` does not
// name ("" if none): a mode that would ignore it reports it instead of doing less than was asked.
inline std::string flag_not_read(const CLI::App& app, const std::string& mode, const std::set<std::string>& reads) {
  for (const CLI::Option* option : app.get_options())
    if (option->count() > 0 && reads.count(option->get_name()) == 0)
      return option->get_name() + " does not apply to " + mode;
  return "";
}

}  // namespace mpcgen::sim::cli
