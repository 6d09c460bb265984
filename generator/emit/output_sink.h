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

  // Writes every file into a staging folder beside `directory`, then renames the folder (or,
  // when `directory` exists, each file, keeping the old ones until all are in place); on any
  // failure the old contents stay and nothing half-written is left. Throws std::runtime_error.
  void write_to(const std::string& directory) const;
  // Names of files that are missing from or differ in `directory` (empty when identical).
  std::vector<std::string> differences_with(const std::string& directory) const;

 private:
  std::map<std::string, std::string> files_;
};

}  // namespace mpcgen
