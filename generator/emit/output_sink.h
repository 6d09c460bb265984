// The generator's output: named files held in memory, so tests can read them without
// touching the disk, then written all at once (atomically) or compared with a folder.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace mpcgen {

class OutputSink {
 public:
  void add(const std::string& file_name, std::string content);
  const std::map<std::string, std::string>& files() const { return files_; }
  const std::string& file(const std::string& file_name) const;  // throws if absent

  // Writes every file to a temporary folder beside `directory`, then renames each into
  // place; on any failure nothing is left half-written. Throws std::runtime_error.
  void write_to(const std::string& directory) const;
  // Names of files that are missing from or differ in `directory` (empty when identical).
  std::vector<std::string> differences_with(const std::string& directory) const;

 private:
  std::map<std::string, std::string> files_;
};

}  // namespace mpcgen
