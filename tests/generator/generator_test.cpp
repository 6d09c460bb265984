// The generator's promises that do not depend on the maths: deterministic output, atomic writes,
// templates that fail on a missing tag, and the command line (--check, --version, --help).
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "emit/output_sink.h"
#include "emit/template_renderer.h"
#include "generate.h"
#include "process_helpers.h"
#include "version.h"

namespace mpcgen_test {
namespace {

std::vector<fs::path> thesis_descriptions() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(EXAMPLES_DIR) / "thesis")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// "" when equal, else the first file and line that differ, for the failure message.
std::string first_difference(const std::vector<std::pair<std::string, std::string>>& a,
                             const std::vector<std::pair<std::string, std::string>>& b) {
  for (std::size_t f = 0; f < std::max(a.size(), b.size()); ++f) {
    if (f >= a.size() || f >= b.size() || a[f].first != b[f].first) {
      return "the file lists differ at '" + (f < a.size() ? a[f].first : std::string("<none>")) + "' / '" +
             (f < b.size() ? b[f].first : std::string("<none>")) + "'";
    }
    const std::vector<std::string> la = lines_of(a[f].second), lb = lines_of(b[f].second);
    for (std::size_t l = 0; l < std::max(la.size(), lb.size()); ++l) {
      const std::string x = l < la.size() ? la[l] : "<end of file>", y = l < lb.size() ? lb[l] : "<end of file>";
      if (x != y) return a[f].first + ":" + std::to_string(l + 1) + ":\n  " + x + "\n  " + y;
    }
    if (a[f].second != b[f].second) return a[f].first + ": differs in line endings";
  }
  return "";
}

std::vector<std::pair<std::string, std::string>> as_list(const std::map<std::string, std::string>& files) {
  return {files.begin(), files.end()};
}

TEST(Determinism, ThesisExamplesExist) { EXPECT_GE(thesis_descriptions().size(), 6u) << EXAMPLES_DIR; }

TEST(Determinism, GeneratingTwiceInOneProcessGivesIdenticalBytes) {
  for (const auto& description : thesis_descriptions()) {
    SCOPED_TRACE(description.string());
    const mpcgen::OutputSink first = mpcgen::generate_from_file(description.string());
    const mpcgen::OutputSink second = mpcgen::generate_from_file(description.string());
    const std::string name = description.stem().string();
    EXPECT_EQ(first.files().size(), 3u);
    for (const char* extension : {".h", ".cpp", ".json"}) EXPECT_EQ(first.files().count(name + extension), 1u) << name + extension;
    EXPECT_EQ(first_difference(as_list(first.files()), as_list(second.files())), "")
        << "two generations in one process differ";
  }
}

// The stage-wise method (solver.method: riccati_interior_point) of a thesis description: the same
// bytes twice, the Riccati interior point instead of the condensed QP in them.
TEST(Determinism, StagewiseMethodGivesIdenticalBytes) {
  const TempDir scratch;
  const fs::path source = fs::path(EXAMPLES_DIR) / "thesis" / "dyn_coupled_hp25.yaml";
  std::string text = read_file(source);
  const std::size_t at = text.find("\nsolver:\n");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 9, "  method: riccati_interior_point\n");
  const fs::path description = scratch / "dyn_coupled_hp25.yaml";
  write_file(description, text);
  const mpcgen::OutputSink first = mpcgen::generate_from_file(description.string());
  const mpcgen::OutputSink second = mpcgen::generate_from_file(description.string());
  EXPECT_EQ(first_difference(as_list(first.files()), as_list(second.files())), "") << "two generations in one process differ";
  const std::string& header = first.files().at("dyn_coupled_hp25.h");
  const std::string& source_file = first.files().at("dyn_coupled_hp25.cpp");
  EXPECT_NE(header.find("constexpr bool kStagewiseMethod = true;"), std::string::npos);
  EXPECT_NE(header.find("constexpr bool kShiftsWarmStart = true;"), std::string::npos) << "the rows' active set can shift";
  EXPECT_NE(header.find("ocp::Ocp<kHorizon, kStageStates"), std::string::npos);
  EXPECT_EQ(header.find("qp::DenseQp"), std::string::npos) << "a stage-wise solver carries no condensed QP";
  EXPECT_NE(source_file.find("void assemble_stages(const Input& in, Workspace& ws)"), std::string::npos);
  EXPECT_EQ(source_file.find("void condense("), std::string::npos);
}

// Separate processes (different addresses, so nothing may depend on pointer order or hashing
// of addresses), a different folder for the description: still the same bytes, and the same
// bytes as the in-process sink.
TEST(Determinism, BinaryRunsAndDescriptionLocationDoNotChangeTheOutput) {
  for (const auto& description : thesis_descriptions()) {
    SCOPED_TRACE(description.string());
    const TempDir scratch;
    const fs::path copy_dir = scratch / "elsewhere";
    fs::create_directories(copy_dir);
    const fs::path copy = copy_dir / description.filename();
    fs::copy_file(description, copy);

    const RunResult a = run_mpcgen({description.string(), "-o", (scratch / "a").string()}, scratch.path());
    const RunResult b = run_mpcgen({copy.string(), "-o", (scratch / "b").string()}, scratch.path());
    ASSERT_EQ(a.exit_code, 0) << a.command << "\n" << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.command << "\n" << b.err;
    const auto files_a = folder_contents(scratch / "a");
    EXPECT_EQ(first_difference(files_a, folder_contents(scratch / "b")), "")
        << "output depends on the run or on where the description is";
    const mpcgen::OutputSink in_process = mpcgen::generate_from_file(description.string());
    EXPECT_EQ(first_difference(files_a, as_list(in_process.files())), "")
        << "the binary's files differ from an in-process generation";
  }
}

TEST(Determinism, NoTimestampsInTheOutput) {
  const std::regex date(R"(\b(19|20)\d\d-[01]\d-[0-3]\d\b)");
  const std::regex time_of_day(R"(\b[0-2]?\d:[0-5]\d:[0-5]\d\b)");
  const std::regex c_date(R"(\b(Jan|Feb|Mar|Apr|May|Jun|Jul|Aug|Sep|Oct|Nov|Dec) [ 0-3]\d (19|20)\d\d\b)");
  const std::regex words(R"(generated (on|at)|timestamp|__DATE__|__TIME__)", std::regex::icase);
  for (const auto& description : thesis_descriptions()) {
    const mpcgen::OutputSink sink = mpcgen::generate_from_file(description.string());
    for (const auto& [name, content] : sink.files()) {
      SCOPED_TRACE(name);
      std::smatch m;
      for (const std::regex* pattern : {&date, &time_of_day, &c_date, &words}) {
        EXPECT_FALSE(std::regex_search(content, m, *pattern)) << "timestamp-like text: '" << m.str() << "'";
      }
    }
  }
}

mpcgen::OutputSink two_files() {
  mpcgen::OutputSink sink;
  sink.add("a.h", "// a\n");
  sink.add("b.cpp", "// b\n");
  return sink;
}

TEST(AtomicWrite, ParentIsARegularFile) {
  const TempDir scratch;
  const fs::path blocker = scratch / "blocker";
  write_file(blocker, "not a folder\n");
  EXPECT_THROW(two_files().write_to((blocker / "out").string()), std::runtime_error);
  EXPECT_TRUE(fs::is_regular_file(blocker));
  EXPECT_EQ(read_file(blocker), "not a folder\n");
  EXPECT_EQ(folder_contents(scratch.path()).size(), 1u) << "something besides the blocker was written";
}

TEST(AtomicWrite, FailingToStageOneFileLeavesNoneOfThem) {
  // Files are staged in name order, a.h < b.cpp < sub/c.h: two are staged already when
  // staging sub/c.h fails (its temporary ".sub/c.h.tmp" would live in a missing folder).
  mpcgen::OutputSink sink = two_files();
  sink.add("sub/c.h", "// c\n");
  const TempDir scratch;
  const fs::path out = scratch / "out";
  EXPECT_THROW(sink.write_to(out.string()), std::runtime_error);
  if (fs::exists(out)) {
    EXPECT_TRUE(folder_contents(out).empty()) << "half-written files left in " << out;
  }
}

TEST(AtomicWrite, WritesEveryFileAndReplacesOldContent) {
  const TempDir scratch;
  const fs::path out = scratch / "out";
  fs::create_directories(out);
  write_file(out / "a.h", "old\n");
  two_files().write_to(out.string());
  EXPECT_EQ(folder_contents(out), (std::vector<std::pair<std::string, std::string>>{{"a.h", "// a\n"}, {"b.cpp", "// b\n"}}));
}

// A file that cannot be replaced (a folder is in its way) must leave the other old files too.
TEST(AtomicWrite, FailingRenameLeavesTheOldFilesInPlace) {
  const TempDir scratch;
  const fs::path out = scratch / "out";
  fs::create_directories(out / "b.cpp");  // a non-empty folder where b.cpp should go
  write_file(out / "b.cpp" / "keep", "x");
  write_file(out / "a.h", "old\n");
  EXPECT_THROW(two_files().write_to(out.string()), std::runtime_error);
  EXPECT_EQ(read_file(out / "a.h"), "old\n") << "a.h was replaced although b.cpp could not be written";
  EXPECT_EQ(read_file(out / "b.cpp" / "keep"), "x") << "the folder in the way was touched";
}

TEST(Templates, MissingTagIsNamed) {
  const std::string& text = mpcgen::embedded_template("solver.h.mustache");
  ASSERT_FALSE(text.empty());
  // The first tag (not a comment) is the first one the renderer looks up.
  const std::regex tag(R"(\{\{([#^/&{]?)\s*([A-Za-z0-9_.]+)\s*\}?\}\})");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, tag));
  const std::string first_tag = m[2];
  try {
    mpcgen::render_template("solver.h.mustache", mpcgen::TemplateData());
    FAIL() << "rendering with no data did not throw";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'" + first_tag + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("solver.h.mustache"), std::string::npos) << message;
  }
}

TEST(Templates, UnknownTemplateThrows) {
  EXPECT_THROW(mpcgen::embedded_template("no_such_template.mustache"), std::runtime_error);
}

class CommandLine : public ::testing::Test {
 protected:
  const fs::path description = fs::path(EXAMPLES_DIR) / "thesis" / "kin_lat_hp10.yaml";
  TempDir scratch;
  fs::path out = scratch / "out";

  RunResult check() { return run_mpcgen({description.string(), "-o", out.string(), "--check"}, scratch.path()); }
  void generate() {
    const RunResult r = run_mpcgen({description.string(), "-o", out.string()}, scratch.path());
    ASSERT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    ASSERT_EQ(folder_contents(out).size(), 3u);
  }
};

TEST_F(CommandLine, CheckPassesOnAFreshGeneration) {
  generate();
  const RunResult r = check();
  EXPECT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
  EXPECT_EQ(r.err, "");
}

TEST_F(CommandLine, CheckFailsWhenOneByteChangedAndWritesNothing) {
  generate();
  const fs::path header = out / "kin_lat_hp10.h";
  std::string content = read_file(header);
  ASSERT_GT(content.size(), 100u);
  content[content.size() / 2] = content[content.size() / 2] == 'x' ? 'y' : 'x';
  write_file(header, content);
  const auto before = folder_contents(out);

  const RunResult r = check();
  EXPECT_EQ(r.exit_code, 1) << r.command << "\n" << r.err;
  EXPECT_NE(r.err.find("kin_lat_hp10.h"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("kin_lat_hp10.cpp"), std::string::npos) << "only the changed file differs:\n" << r.err;
  EXPECT_TRUE(folder_contents(out) == before) << "--check modified the folder";
}

TEST_F(CommandLine, CheckFailsOnAMissingFile) {
  generate();
  fs::remove(out / "kin_lat_hp10.json");
  EXPECT_EQ(check().exit_code, 1);
  EXPECT_FALSE(fs::exists(out / "kin_lat_hp10.json")) << "--check wrote a file";
}

TEST_F(CommandLine, CheckFailsOnAMissingFolder) {
  EXPECT_NE(check().exit_code, 0);
  EXPECT_FALSE(fs::exists(out)) << "--check created the output folder";
}

TEST_F(CommandLine, Version) {
  const RunResult r = run_mpcgen({"--version"}, scratch.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(std::string("mpcgen ") + mpcgen::kMpcgenVersion), std::string::npos) << r.out;
}

TEST_F(CommandLine, Help) {
  const RunResult r = run_mpcgen({"--help"}, scratch.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* word : {"--check", "--output", "--version", "description"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word << " not in the help:\n" << r.out;
  }
}

TEST_F(CommandLine, MissingDescriptionFileIsAnError) {
  const RunResult r = run_mpcgen({(scratch / "absent.yaml").string(), "-o", out.string()}, scratch.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("absent.yaml: error: cannot open the description file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// An empty name is a usage error before any work, naming the flag; it used to fail only after the
// generation, in a file-system message ("cannot rename ./..mpcgen-staging to ").
TEST_F(CommandLine, EmptyNamesAreRejectedBeforeAnyWork) {
  const RunResult no_description = run_mpcgen({"", "-o", out.string()}, scratch.path());
  EXPECT_EQ(no_description.exit_code, 1);
  EXPECT_NE(no_description.err.find("description: '' is not a file name"), std::string::npos) << no_description.err;
  const RunResult no_folder = run_mpcgen({description.string(), "-o", ""}, scratch.path());
  EXPECT_EQ(no_folder.exit_code, 1);
  EXPECT_NE(no_folder.err.find("--output: '' is not a folder name"), std::string::npos) << no_folder.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace mpcgen_test
