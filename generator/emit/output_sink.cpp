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
  const fs::path target = fs::path(directory).lexically_normal();
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create " + parent.string() + ": " + ec.message());
  // Stage everything in a sibling folder (same file system, so renames are atomic).
  const fs::path stage = parent / ("." + target.filename().string() + ".mpcgen-staging");
  fs::remove_all(stage, ec);
  fs::create_directory(stage, ec);
  if (ec) throw std::runtime_error("cannot create " + stage.string() + ": " + ec.message());
  auto fail = [&stage](const std::string& message) {
    std::error_code ignored;
    fs::remove_all(stage, ignored);
    throw std::runtime_error(message);
  };
  for (const auto& [name, content] : files_) {
    std::ofstream out(stage / name, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    if (!out) fail("cannot write " + (stage / name).string());
  }
  if (!fs::exists(target)) {
    fs::rename(stage, target, ec);  // a new folder appears whole or not at all
    if (ec) fail("cannot rename " + stage.string() + " to " + target.string() + ": " + ec.message());
    return;
  }
  // An existing folder: refuse to replace anything that is not a regular file, then keep each
  // old file as a backup until every new one is in place.
  for (const auto& [name, content] : files_) {
    const fs::path existing = target / name;
    if (fs::exists(existing) && !fs::is_regular_file(existing)) {
      fail("cannot write " + existing.string() + ": something other than a file is in the way");
    }
  }
  std::vector<std::string> replaced, installed;
  auto roll_back = [&] {
    std::error_code ignored;
    for (const auto& name : installed) fs::remove(target / name, ignored);
    for (const auto& name : replaced) fs::rename(stage / (name + ".old"), target / name, ignored);
  };
  for (const auto& [name, content] : files_) {
    if (fs::exists(target / name)) {
      fs::rename(target / name, stage / (name + ".old"), ec);
      if (ec) {
        roll_back();
        fail("cannot replace " + (target / name).string() + ": " + ec.message());
      }
      replaced.push_back(name);
    }
    fs::rename(stage / name, target / name, ec);
    if (ec) {
      roll_back();
      fail("cannot write " + (target / name).string() + ": " + ec.message());
    }
    installed.push_back(name);
  }
  fs::remove_all(stage, ec);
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
