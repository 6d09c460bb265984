// A small sweep through the real mpcsim: on local threads, as one job per command, under GNU
// parallel (with its joblog and --resume), and as a Slurm array: on a single-node Slurm this test
// starts itself (slurmctld + slurmd, a generated slurm.conf, no munge: auth/none) where it runs as
// root with Slurm installed, and in any case by running the array script once per task with
// SLURM_ARRAY_TASK_ID set, as Slurm would. Five short runs on a 20 m straight road.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mpcgen/sim/sweep/sweep_scripts.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kMpcsim = MPCSIM_PROGRAM;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int exit_code;
  std::string output;  // stdout and stderr
};

// Runs a shell command line (its words already quoted), capturing its combined output.
Outcome run(const std::string& command, const fs::path& dir) {
  const fs::path out = dir / "command_output.txt";
  const int status = std::system(("( " + command + " ) > " + mpcgen::sim::sweep::shell_quoted(out.string()) + " 2>&1").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out)};
}

bool on_path(const std::string& program) { return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0; }

// A Slurm daemon: on PATH, or in /usr/sbin where Debian puts them (root's PATH may lack it).
std::string daemon_program(const std::string& name) {
  if (on_path(name)) return name;
  const std::string sbin = "/usr/sbin/" + name;
  return ::access(sbin.c_str(), X_OK) == 0 ? sbin : "";
}

std::vector<json> json_lines(const std::string& text) {
  std::vector<json> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(json::parse(l));
  return out;
}

// Every field but the measured step times, which differ from run to run.
json without_timing(json j) {
  for (const char* k : {"tsol_median_us", "tsol_mean_us", "tsol_p99_us", "tsol_max_us"}) j.erase(k);
  return j;
}

class SweepRunners : public testing::Test {
 protected:
  void SetUp() override {
    const std::string test = testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("mpcgen_sweep_" + test + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    {
      std::ofstream road(dir_ / "straight.csv");
      road << "# 20 m straight, 2 m wide\n";
      for (int i = 0; i <= 200; ++i) road << i * 0.1 << ",0\n";
    }
    // 2 x 2 grid jobs and one that runs out of time (a failed closed loop: a result, not an error).
    std::ofstream spec(dir_ / "small.yaml");
    spec << "name: small\n"
            "defaults: {variant: kin_lat_hp10, plant: kinematic, road: straight.csv}\n"
            "grid:\n"
            "  speed: [5, 8]\n"
            "  offset: [0, 0.3]\n"
            "runs:\n"
            "  - {speed: 8, max_time: 0.5}\n";
    spec_ = (dir_ / "small.yaml").string();
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  std::string sweep(const std::string& args) const {
    return mpcgen::sim::sweep::shell_quoted(kMpcsim) + " sweep " + mpcgen::sim::sweep::shell_quoted(spec_) + " " + args;
  }
  std::string q(const fs::path& p) const { return mpcgen::sim::sweep::shell_quoted(p.string()); }

  // The job files of the results folder, in name (= job) order.
  std::vector<fs::path> result_files(const fs::path& results) const {
    std::vector<fs::path> files;
    if (fs::exists(results))
      for (const auto& e : fs::directory_iterator(results))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
  }

  // merge of the results folder: every job there, 4 ok and the unfinished one.
  void expect_merged(const fs::path& results) {
    std::string files;
    for (const fs::path& f : result_files(results)) files += " " + q(f);
    const Outcome merged = run(mpcgen::sim::sweep::shell_quoted(kMpcsim) + " merge" + files + " --by sweep --csv " +
                                   q(dir_ / "table.csv") + " --markdown " + q(dir_ / "table.md"),
                               dir_);
    ASSERT_EQ(merged.exit_code, 0) << merged.output;
    const std::string csv = read_text(dir_ / "table.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "sweep,runs,ok,completed,left_road,measured,zmax_cm_median,dz_cm_median,udev_deg_median,tsol_median_us_median");
    EXPECT_EQ(csv.substr(csv.find('\n') + 1, std::string("small,5,4,4,0,5,").size()), "small,5,4,4,0,5,") << csv;
    EXPECT_NE(read_text(dir_ / "table.md").find("| small | 5 | 4 | 4 | 0 |"), std::string::npos);
  }

  fs::path dir_;
  std::string spec_;
};

TEST_F(SweepRunners, LocalThreadsWriteOneLinePerJobInOrderAndMatchSingleJobs) {
  const Outcome all = run(sweep("--threads 2 --output " + q(dir_ / "all.jsonl")), dir_);
  ASSERT_EQ(all.exit_code, 0) << all.output;
  EXPECT_NE(all.output.find("5 jobs on 2 threads: 5 ran (4 ok, 1 failed closed loops), 0 errors"), std::string::npos)
      << all.output;
  const std::vector<json> lines = json_lines(read_text(dir_ / "all.jsonl"));
  ASSERT_EQ(lines.size(), 5u);
  const double speeds[] = {5, 5, 8, 8, 8}, offsets[] = {0, 0.3, 0, 0.3, 0};
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(lines[k]["job"], k);
    EXPECT_EQ(lines[k]["jobs"], 5);
    EXPECT_EQ(lines[k]["speed"], speeds[k]);
    EXPECT_EQ(lines[k]["offset"], offsets[k]);
    EXPECT_EQ(lines[k]["failure"], k == 4) << lines[k];
  }
  EXPECT_EQ(lines[4]["result"], "FAIL(unfinished)");
  const Outcome one = run(sweep("--job 3"), dir_);
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_EQ(without_timing(json::parse(one.output)), without_timing(lines[3]));
}

TEST_F(SweepRunners, FlagsAreValidated) {
  auto expect_error = [&](const std::string& args, const std::string& message) {
    const Outcome o = run(sweep(args), dir_);
    EXPECT_EQ(o.exit_code, 1) << args << "\n" << o.output;
    EXPECT_NE(o.output.find(message), std::string::npos) << args << "\n" << o.output;
  };
  expect_error("--job 5", "--job: 5 is not a job of");
  expect_error("--job -1", "--job: '-1' is not a job number (0, 1, 2, ...)");  // (it wrapped to 2^64 - 1)
  expect_error("--threads 0", "--threads");
  expect_error("--parallel-jobs " + q(dir_ / "j.txt"), "--parallel-jobs requires --results-dir");
  expect_error("--job 1 --threads 2", "excludes");
  expect_error("--results-dir " + q(dir_ / "r"), "--results-dir: goes with --job, --parallel-jobs or --slurm-script");
  const Outcome missing = run(mpcgen::sim::sweep::shell_quoted(kMpcsim) + " sweep " + q(dir_ / "none.yaml"), dir_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("none.yaml:1:1: error: cannot read the sweep spec"), std::string::npos) << missing.output;
  const Outcome merge = run(mpcgen::sim::sweep::shell_quoted(kMpcsim) + " merge " + q(dir_ / "small.yaml") + " --by ,", dir_);
  EXPECT_EQ(merge.exit_code, 1);
  EXPECT_NE(merge.output.find("--by"), std::string::npos) << merge.output;
}

// An empty file, folder or field name is a usage error (exit 1, naming the flag) before any work:
// `--log ''` used to run without a log, and `--job 0 --output ''` ran the job, then failed in a
// file-system message that named no flag.
TEST_F(SweepRunners, EmptyNamesAreRejectedBeforeAnyWork) {
  const std::string mpcsim = mpcgen::sim::sweep::shell_quoted(kMpcsim);
  const std::string lines = q(dir_ / "small.yaml");  // (never read: the flags fail first)
  const fs::path results = dir_ / "results";
  const struct {
    std::string args, message;
  } cases[] = {
      {"-c kin_lat_hp25 --log ''", "--log: '' is not a file name"},
      {"-c kin_lat_hp25 --plots ''", "--plots: '' is not a file name prefix"},
      {"-c kin_lat_hp25 -r ''", "--path: '' is not a path"},
      {"--weights ''", "--weights: '' is not a file name"},
      {"--thesis --markdown ''", "--markdown: '' is not a file name"},
      {"--thesis --retuned-weights ''", "mpcsim: --retuned-weights: '' is not a directory"},  // (the folder check)
      {"sweep ''", "spec: '' is not a file name"},
      {"sweep " + q(spec_) + " --job 0 --output ''", "--output: '' is not a file name"},
      {"sweep " + q(spec_) + " --job 0 --results-dir ''", "--results-dir: '' is not a folder name"},
      {"sweep " + q(spec_) + " --parallel-jobs '' --results-dir " + q(results), "--parallel-jobs: '' is not a file name"},
      {"sweep " + q(spec_) + " --slurm-script '' --results-dir " + q(results), "--slurm-script: '' is not a file name"},
      {"merge " + lines + " --markdown ''", "--markdown: '' is not a file name"},
      {"merge " + lines + " --csv ''", "--csv: '' is not a file name"},
      {"merge " + lines + " --plot '' --x speed --y zmax_cm", "--plot: '' is not a file name"},
      {"merge " + lines + " --plot p.png --x speed --y ''", "--y: '' is not a field name"},
      {"tune ''", "spec: '' is not a file name"},
      {"tune " + q(spec_) + " -o ''", "--output-dir: '' is not a folder name"},
  };
  for (const auto& c : cases) {
    const Outcome o = run(mpcsim + " " + c.args, dir_);
    EXPECT_EQ(o.exit_code, 1) << c.args << "\n" << o.output;
    EXPECT_NE(o.output.find(c.message), std::string::npos) << c.args << "\n" << o.output;
    EXPECT_EQ(o.output.find("\"job\":"), std::string::npos) << c.args << ": a job ran\n" << o.output;
  }
  EXPECT_FALSE(fs::exists(results)) << "a rejected command created the results folder";
}

TEST_F(SweepRunners, GnuParallelRunsTheJobListAndResumes) {
  if (!on_path("parallel")) GTEST_SKIP() << "GNU parallel is not installed (.ci/install-deps installs it)";
  const fs::path results = dir_ / "results", jobs = dir_ / "jobs.txt", log = dir_ / "joblog";
  ASSERT_EQ(run(sweep("--parallel-jobs " + q(jobs) + " --results-dir " + q(results)), dir_).exit_code, 0);
  std::istringstream list(read_text(jobs));
  std::vector<std::string> commands;
  for (std::string l; std::getline(list, l);) commands.push_back(l);
  ASSERT_EQ(commands.size(), 5u);
  EXPECT_NE(commands[4].find(" sweep " + spec_ + " --job 4 --results-dir " + results.string()), std::string::npos)
      << commands[4];
  const std::string parallel = "parallel --will-cite --joblog " + q(log) + " --resume -j 2 < " + q(jobs);
  const Outcome first = run(parallel, dir_);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_EQ(result_files(results).size(), 5u);
  EXPECT_EQ(result_files(results)[0].filename(), "job-0.json");
  expect_merged(results);

  // --resume skips the jobs the joblog has: a second pass runs none and writes nothing.
  fs::remove(result_files(results)[2]);
  ASSERT_EQ(run(parallel, dir_).exit_code, 0);
  EXPECT_EQ(result_files(results).size(), 4u);
  // merge names the job that wrote no line.
  std::string files;
  for (const fs::path& f : result_files(results)) files += " " + q(f);
  const Outcome incomplete = run(mpcgen::sim::sweep::shell_quoted(kMpcsim) + " merge" + files, dir_);
  EXPECT_EQ(incomplete.exit_code, 1);
  EXPECT_NE(incomplete.output.find("sweep small: 1 of 5 jobs wrote no line (jobs 2)"), std::string::npos)
      << incomplete.output;
}

TEST_F(SweepRunners, GnuParallelReportsACrashedJob) {
  if (!on_path("parallel")) GTEST_SKIP() << "GNU parallel is not installed (.ci/install-deps installs it)";
  const fs::path results = dir_ / "results", jobs = dir_ / "jobs.txt", log = dir_ / "joblog";
  ASSERT_EQ(run(sweep("--parallel-jobs " + q(jobs) + " --results-dir " + q(results)), dir_).exit_code, 0);
  // The road vanishes between writing the job list and running it: every job's spec check fails.
  fs::rename(dir_ / "straight.csv", dir_ / "moved.csv");
  const Outcome o = run("parallel --will-cite --joblog " + q(log) + " -j 2 < " + q(jobs), dir_);
  EXPECT_EQ(o.exit_code, 5) << o.output;  // parallel's exit status: the number of failed jobs
  EXPECT_NE(o.output.find("road 'straight.csv'"), std::string::npos) << o.output;
  EXPECT_TRUE(result_files(results).empty());
  // Column 7 of the joblog is each job's exit value.
  std::istringstream joblog(read_text(log));
  std::string header, row;
  std::getline(joblog, header);
  int failed = 0;
  while (std::getline(joblog, row)) {
    std::istringstream fields(row);
    std::string field;
    for (int c = 0; c < 7; ++c) std::getline(fields, field, '\t');
    failed += field == "1" ? 1 : 0;
  }
  EXPECT_EQ(failed, 5);
  // With the road back, --resume-failed reruns exactly the failed jobs.
  fs::rename(dir_ / "moved.csv", dir_ / "straight.csv");
  const Outcome rerun = run("parallel --will-cite --joblog " + q(log) + " --resume-failed -j 2 < " + q(jobs), dir_);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(result_files(results).size(), 5u);
}

TEST_F(SweepRunners, SlurmArrayScriptRunsEachTaskAsSlurmWould) {
  const fs::path results = dir_ / "results", script = dir_ / "small.sbatch";
  ASSERT_EQ(run(sweep("--slurm-script " + q(script) + " --results-dir " + q(results)), dir_).exit_code, 0);
  const std::string text = read_text(script);
  EXPECT_NE(text.find("#SBATCH --array=0-4\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#SBATCH --output=" + results.string() + "/slurm-%A_%a.out\n"), std::string::npos) << text;
  EXPECT_NE(text.find("--job \"$SLURM_ARRAY_TASK_ID\""), std::string::npos) << text;
  for (int task = 0; task < 5; ++task) {
    const Outcome o = run("SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " + q(script), dir_);
    ASSERT_EQ(o.exit_code, 0) << o.output;
  }
  ASSERT_EQ(result_files(results).size(), 5u);
  expect_merged(results);
  // Without a task number (not under Slurm) the script stops before running anything.
  EXPECT_NE(run("env -u SLURM_ARRAY_TASK_ID bash " + q(script), dir_).exit_code, 0);
}

// A port nobody listens on right now, for the test's own slurmctld and slurmd.
int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t size = sizeof a;
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &size);
  ::close(s);
  return ntohs(a.sin_port);
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  if (posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// slurmctld and slurmd on this machine, configured in a temporary folder; stopped (by their
// process ids) when the test ends.
class SingleNodeSlurm {
 public:
  explicit SingleNodeSlurm(const fs::path& dir) : dir_(dir) {
    const int controller_port = free_port();
    int node_port = free_port();
    while (node_port == controller_port) node_port = free_port();
    fs::create_directories(dir / "state");
    fs::create_directories(dir / "spool");
    std::ofstream conf(dir / "slurm.conf");
    conf << "ClusterName=mpcgentest\nSlurmctldHost=localhost\n"
         << "SlurmctldPort=" << controller_port << "\nSlurmdPort=" << node_port << "\n"
         << "AuthType=auth/none\nCredType=cred/none\nSlurmUser=root\nSlurmdUser=root\n"
         << "StateSaveLocation=" << (dir / "state").string() << "\nSlurmdSpoolDir=" << (dir / "spool").string() << "\n"
         << "SlurmctldPidFile=" << (dir / "slurmctld.pid").string() << "\nSlurmdPidFile=" << (dir / "slurmd.pid").string() << "\n"
         << "SlurmctldLogFile=" << (dir / "slurmctld.log").string() << "\nSlurmdLogFile=" << (dir / "slurmd.log").string() << "\n"
         << "ProctrackType=proctrack/pgid\nTaskPlugin=task/none\nJobAcctGatherType=jobacct_gather/none\n"
         << "SchedulerType=sched/builtin\nSelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n"
         << "ReturnToService=2\nMpiDefault=none\n"
         // 8 CPUs whatever the machine has (config_overrides: slurmd takes the configured count), so
         // the five short tasks start at once instead of in rounds a few seconds apart.
         << "SlurmdParameters=config_overrides\nNodeName=localhost CPUs=8 State=UNKNOWN\n"
         << "PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n";
    conf.close();
    conf_ = (dir / "slurm.conf").string();
    ::setenv("SLURM_CONF", conf_.c_str(), 1);
    controller_ = spawn({daemon_program("slurmctld"), "-D", "-f", conf_}, dir / "slurmctld.out");
    node_ = spawn({daemon_program("slurmd"), "-D", "-f", conf_, "-N", "localhost"}, dir / "slurmd.out");
  }
  ~SingleNodeSlurm() {
    for (pid_t p : {node_, controller_})
      if (p > 0) {
        ::kill(p, SIGTERM);
        ::waitpid(p, nullptr, 0);
      }
    ::unsetenv("SLURM_CONF");
  }
  // The node is idle within `seconds`.
  bool ready(int seconds) const {
    if (controller_ <= 0 || node_ <= 0) return false;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (std::chrono::steady_clock::now() < until) {
      if (run("sinfo -h -o %T", dir_).output.find("idle") != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return false;
  }
  std::string logs() const {
    return read_text(dir_ / "slurmctld.out") + read_text(dir_ / "slurmd.out") + read_text(dir_ / "slurmctld.log") +
           read_text(dir_ / "slurmd.log");
  }

 private:
  fs::path dir_;
  std::string conf_;
  pid_t controller_ = -1, node_ = -1;
};

TEST_F(SweepRunners, SlurmArrayOnASingleNodeSlurm) {
  if (::geteuid() != 0 || daemon_program("slurmctld").empty() || daemon_program("slurmd").empty() || !on_path("sbatch"))
    GTEST_SKIP() << "needs root and Slurm (Debian slurm-wlm; .ci/install-deps installs it): the array script is "
                    "still run task by task in SlurmArrayScriptRunsEachTaskAsSlurmWould";
  const fs::path results = dir_ / "results", script = dir_ / "small.sbatch";
  ASSERT_EQ(run(sweep("--slurm-script " + q(script) + " --results-dir " + q(results)), dir_).exit_code, 0);
  SingleNodeSlurm slurm(dir_ / "slurm");
  ASSERT_TRUE(slurm.ready(20)) << slurm.logs();
  const Outcome submitted = run("sbatch --parsable " + q(script), dir_);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output << slurm.logs();
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (result_files(results).size() < 5 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(result_files(results).size(), 5u) << slurm.logs();
  expect_merged(results);
  // Slurm wrote each task's log where the script's --output says.
  int logs = 0;
  for (const auto& e : fs::directory_iterator(results)) logs += e.path().extension() == ".out" ? 1 : 0;
  EXPECT_EQ(logs, 5);
}

}  // namespace
