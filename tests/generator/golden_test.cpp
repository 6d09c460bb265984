// The checked-in generated/ folder is exactly what the generator makes of examples/: every
// description regenerated in memory must match its folder byte for byte, and every folder
// must have a description.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "generate.h"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> example_descriptions() {
  std::vector<fs::path> out;
  for (const auto& entry : fs::recursive_directory_iterator(EXAMPLES_DIR)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string regenerate_hint(const fs::path& description) {
  const std::string stem = description.stem().string();
  return "regenerate with: cmake --build build --target regenerate   (or: build/generator/mpcgen " +
         fs::relative(description, fs::path(EXAMPLES_DIR).parent_path()).string() + " -o generated/" + stem + ")";
}

TEST(Golden, GeneratedFolderMatchesAFreshGenerationOfEveryExample) {
  const auto descriptions = example_descriptions();
  ASSERT_FALSE(descriptions.empty());
  for (const auto& description : descriptions) {
    const std::string stem = description.stem().string();
    const fs::path folder = fs::path(GENERATED_DIR) / stem;
    const mpcgen::OutputSink sink = mpcgen::generate_from_file(description.string());
    for (const auto& [name, content] : sink.files()) {
      ASSERT_TRUE(fs::exists(folder / name)) << "generated/" << stem << "/" << name << " is missing; " << regenerate_hint(description);
      EXPECT_TRUE(read(folder / name) == content)
          << "generated/" << stem << "/" << name << " differs from a fresh generation of " << description.filename().string()
          << "; " << regenerate_hint(description);
    }
    std::set<std::string> expected;
    for (const auto& [name, content] : sink.files()) expected.insert(name);
    for (const auto& entry : fs::directory_iterator(folder)) {
      EXPECT_TRUE(expected.count(entry.path().filename().string()))
          << "generated/" << stem << "/" << entry.path().filename().string() << " is not produced by the generator";
    }
  }
}

TEST(Golden, EveryGeneratedFolderHasADescription) {
  std::set<std::string> stems;
  for (const auto& d : example_descriptions()) stems.insert(d.stem().string());
  for (const auto& entry : fs::directory_iterator(GENERATED_DIR)) {
    if (!entry.is_directory()) continue;
    EXPECT_TRUE(stems.count(entry.path().filename().string()))
        << "generated/" << entry.path().filename().string() << " has no description under examples/: delete it";
  }
}

}  // namespace
