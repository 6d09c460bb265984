// Helpers shared by the generator tests: a fresh temporary folder per test, running the mpcgen
// binary with its output captured, reading files back.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpcgen_test {

namespace fs = std::filesystem;

// A folder of its own under the system temp dir, removed again at the end of the scope.
// mkdtemp keeps parallel ctest runs apart.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "mpcgen_test_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_file(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
}

inline std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct RunResult {
  int exit_code = -1;  // -1 if the process did not exit normally
  std::string out, err;
  std::string command;
};

// Runs the mpcgen binary with `arguments`; stdout and stderr go to files in `scratch`.
inline RunResult run_mpcgen(const std::vector<std::string>& arguments, const fs::path& scratch) {
  RunResult result;
  result.command = shell_quote(MPCGEN_EXECUTABLE);
  for (const auto& a : arguments) result.command += " " + shell_quote(a);
  const fs::path out = scratch / "mpcgen.stdout", err = scratch / "mpcgen.stderr";
  const int status = std::system((result.command + " >" + shell_quote(out.string()) + " 2>" +
                                  shell_quote(err.string())).c_str());
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  result.out = read_file(out);
  result.err = read_file(err);
  fs::remove(out);
  fs::remove(err);
  return result;
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Every regular file below `dir`, as relative path -> content.
inline std::vector<std::pair<std::string, std::string>> folder_contents(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.emplace_back(fs::relative(entry.path(), dir).string(), read_file(entry.path()));
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace mpcgen_test
