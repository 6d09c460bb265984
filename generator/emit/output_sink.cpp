#include "emit/output_sink.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace mpcgen {

namespace fs = std::filesystem;

void OutputSink::add(const std::string& file_name, std::string content) {
  files_[file_name] = std::move(content);
}

const std::string& OutputSink::file(const std::string& file_name) const {
  const auto it = files_.find(file_name);
  if (it == files_.end()) throw std::out_of_range("no generated file named " + file_name);
  return it->second;
}

void OutputSink::write_to(const std::string& directory) const {
  const fs::path target(directory);
  std::error_code ec;
  fs::create_directories(target, ec);
  if (ec) throw std::runtime_error("cannot create output folder " + directory + ": " + ec.message());
  // Temporary files live in the target folder so that rename() never crosses file systems.
  std::vector<std::pair<fs::path, fs::path>> staged;
  auto discard = [&staged] {
    std::error_code ignored;
    for (const auto& [temporary, final_path] : staged) fs::remove(temporary, ignored);
  };
  for (const auto& [name, content] : files_) {
    const fs::path final_path = target / name;
    const fs::path temporary = target / ("." + name + ".tmp");
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    staged.emplace_back(temporary, final_path);
    if (!out) {
      discard();
      throw std::runtime_error("cannot write " + temporary.string());
    }
  }
  for (const auto& [temporary, final_path] : staged) {
    fs::rename(temporary, final_path, ec);
    if (ec) {
      discard();
      throw std::runtime_error("cannot rename " + temporary.string() + " to " + final_path.string() + ": " + ec.message());
    }
  }
}

std::vector<std::string> OutputSink::differences_with(const std::string& directory) const {
  std::vector<std::string> differing;
  for (const auto& [name, content] : files_) {
    std::ifstream in(fs::path(directory) / name, std::ios::binary);
    std::ostringstream existing;
    if (in) existing << in.rdbuf();
    if (!in || existing.str() != content) differing.push_back(name);
  }
  return differing;
}

}  // namespace mpcgen
