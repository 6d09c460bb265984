// What every fuzz target treats as a finding: an exception that is not the reader's own
// located error, or an error message without its location. abort() so libFuzzer (and the
// replay test of the normal build) report the input.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>

namespace mpcgen_fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

// True if `message` starts with "<file>:<line>:" (and ":<column>:" when `with_column`).
inline bool is_located(const std::string& message, const std::string& file, bool with_column) {
  static const std::regex line_and_column(R"(^\S+:[1-9][0-9]*:[1-9][0-9]*: )");
  static const std::regex line_only(R"(^\S+:[0-9]+: )");
  return message.rfind(file + ":", 0) == 0 && std::regex_search(message, with_column ? line_and_column : line_only);
}

}  // namespace mpcgen_fuzz
