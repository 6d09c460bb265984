// Every description in malformed/ has exactly one defect and begins with
//   # expect: <line>:<column>: <part of the message>
// Running the mpcgen binary on it must exit with status 1 (a description error, not an internal
// one), print exactly one line "<file>:<line>:<column>: error: <message>" on stderr, nothing on
// stdout, and leave the output folder absent or empty.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "process_helpers.h"

namespace mpcgen_test {
namespace {

std::vector<std::string> malformed_files() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(MALFORMED_DIR)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

struct Expectation {
  int line = 0, column = 0;
  std::string substring;
};

// Parses the first line of the file; fails the test (and returns false) if it is malformed.
bool read_expectation(const fs::path& file, Expectation& e) {
  const std::vector<std::string> lines = lines_of(read_file(file));
  static const std::regex expect(R"(^# expect: (\d+):(\d+): (.+)$)");
  std::smatch m;
  if (lines.empty() || !std::regex_match(lines[0], m, expect)) {
    ADD_FAILURE() << file << " does not begin with '# expect: <line>:<column>: <message part>'";
    return false;
  }
  e.line = std::stoi(m[1]);
  e.column = std::stoi(m[2]);
  e.substring = m[3];
  return true;
}

TEST(MalformedDescriptions, AtLeastThirtyFiles) {
  EXPECT_GE(malformed_files().size(), 30u) << "in " << MALFORMED_DIR;
}

class MalformedDescription : public ::testing::TestWithParam<std::string> {};

TEST_P(MalformedDescription, GivesOneLocatedErrorAndNoOutput) {
  const fs::path file = fs::path(MALFORMED_DIR) / (GetParam() + ".yaml");
  Expectation expected;
  ASSERT_TRUE(read_expectation(file, expected));

  const TempDir scratch;
  const fs::path output = scratch / "out";
  const RunResult run = run_mpcgen({file.string(), "-o", output.string()}, scratch.path());

  EXPECT_EQ(run.exit_code, 1) << run.command << "\nstderr:\n" << run.err;
  EXPECT_EQ(run.out, "") << run.command;
  const std::vector<std::string> lines = lines_of(run.err);
  ASSERT_EQ(lines.size(), 1u) << run.command << "\nexpected exactly one error line, stderr:\n" << run.err;
  const std::string prefix = file.string() + ":" + std::to_string(expected.line) + ":" +
                             std::to_string(expected.column) + ": error: ";
  EXPECT_EQ(lines[0].rfind(prefix, 0), 0u) << "expected the line to start with\n  " << prefix << "\ngot\n  " << lines[0];
  EXPECT_NE(lines[0].find(expected.substring), std::string::npos)
      << "expected the message to contain\n  " << expected.substring << "\ngot\n  " << lines[0];

  // Nothing half-written: the folder was not created, or it was left empty.
  if (fs::exists(output)) {
    EXPECT_TRUE(fs::is_directory(output) && fs::is_empty(output)) << output << " is not empty";
  }
  // And nothing else appeared beside it (temporary files, a differently named folder).
  EXPECT_TRUE(fs::is_empty(scratch.path()) || (fs::exists(output) && std::distance(fs::directory_iterator(scratch.path()), fs::directory_iterator()) == 1))
      << "unexpected files in " << scratch.path();
}

INSTANTIATE_TEST_SUITE_P(Files, MalformedDescription, ::testing::ValuesIn(malformed_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace mpcgen_test
