// Interrupts: a long `lamb` run sent SIGINT (then one sent SIGTERM), and `validation` sent SIGTERM in its
// ground stage, stop within a second, with exit code
// 128 + the signal, the message naming the signal, and no output folder left behind; `validation` stopped in
// its ground stage leaves no process of its own (the stages run in its process) and no staging folder
// anywhere under an output folder that an earlier run wrote, whose files stay; the staging folders that dead
// runs left (SIGKILL) are removed by the next run into the same folder.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <cerrno>

#include "../support/files.hpp"
#include "../support/process.hpp"
#include "roadvib/common/output_dir.hpp"

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int exit_code = -1;
  double seconds_after_signal = 0;
  std::string stderr_text;
  bool out_exists = true;
};

/// Starts `exe` with `args` (--out is appended), waits until its output folder exists and `delay_ms` more,
/// sends `sig` and waits for it.
Outcome interrupt_program(const char* exe, std::vector<std::string> args, int sig, int delay_ms) {
  const fs::path scratch = fs::temp_directory_path() / ("roadvib_interrupt_" + std::to_string(::getpid()) + "_" + std::to_string(sig));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const fs::path out = scratch / "out", err = scratch / "stderr.txt";
  args.push_back("--out"), args.push_back(out.string());
  const pid_t pid = roadvib::test::spawn_logged(exe, std::move(args), err);
  for (int i = 0; i < 600 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  const auto t0 = std::chrono::steady_clock::now();
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  Outcome o;
  o.seconds_after_signal = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.exit_code = roadvib::test::exit_code(status);
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  o.stderr_text = ss.str();
  o.out_exists = fs::exists(out);
  fs::remove_all(scratch);
  return o;
}

/// A long lamb run (minutes of stepping at this resolution: certainly still running when the signal comes).
Outcome interrupt_lamb(int sig) {
  return interrupt_program(ROADVIB_EXE_lamb, {"--duration-s", "20", "--size-m", "1.5", "--receivers-m", "8"}, sig, 1500);
}

}  // namespace

TEST(Interrupt, SigintStopsTheRunCleanly) {
  const auto o = interrupt_lamb(SIGINT);
  EXPECT_EQ(o.exit_code, 128 + SIGINT) << o.stderr_text;
  EXPECT_NE(o.stderr_text.find("interrupted by SIGINT"), std::string::npos) << o.stderr_text;
  EXPECT_FALSE(o.out_exists);
  EXPECT_LT(o.seconds_after_signal, 5.0);
}

TEST(Interrupt, SigtermStopsTheRunCleanly) {
  const auto o = interrupt_lamb(SIGTERM);
  EXPECT_EQ(o.exit_code, 128 + SIGTERM) << o.stderr_text;
  EXPECT_NE(o.stderr_text.find("interrupted by SIGTERM"), std::string::npos) << o.stderr_text;
  EXPECT_FALSE(o.out_exists);
}

TEST(Interrupt, StagingFoldersOfDeadRunsAreRemovedLiveOnesKept) {
  const fs::path dir = fs::temp_directory_path() / ("roadvib_stale_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const pid_t child = ::fork();  // a process that is gone once waited for: its PID names a dead run
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const fs::path dead = dir / (".partial-" + std::to_string(child)), alive = dir / ".partial-1";  // PID 1 lives
  fs::create_directories(dead / "sub");
  fs::create_directories(alive);
  std::ofstream(dir / "receivers.csv") << "t_s\n0\n";
  {
    roadvib::OutputDir out(dir);
  }
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(dir / "receivers.csv"));  // a finished run's files are not touched
  fs::remove_all(dir);
}

#ifdef ROADVIB_EXE_validation
namespace {

/// The processes whose parent is `pid` (from /proc/PID/stat).
std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string stat;
    std::getline(in, stat);
    const auto close = stat.rfind(')');  // "PID (COMM) STATE PPID ..."
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 1));
    std::string state;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid == pid) out.push_back(pid_t(std::stol(name)));
  }
  return out;
}

/// Every ".partial-*" folder under root.
std::vector<fs::path> staging_folders(const fs::path& root) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->path().filename().string().rfind(".partial-", 0) == 0) out.push_back(it->path());
  return out;
}

/// `validation --direct --out out` (output into `log`) in a process group of its own; returns once its ground
/// stage is stepping (the ground stage's staging folder exists inside the run's), or after a minute.
pid_t start_validation_in_ground_stage(const fs::path& out, const fs::path& log) {
  const pid_t pid = roadvib::test::spawn_logged(ROADVIB_EXE_validation, {"--direct", "--out", out.string()}, log, true);
  const std::string staging = ".partial-" + std::to_string(pid);
  const fs::path ground = out / staging / "ground" / staging;
  for (int i = 0; i < 1200 && !fs::exists(ground); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(fs::exists(ground)) << "the ground stage did not start";
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // stepping
  return pid;
}

/// A scratch folder for one test.
fs::path scratch_folder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("roadvib_interrupt_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(Interrupt, ValidationStoppedInItsGroundStageLeavesNoProcessAndNoStagingFolder) {
  // Processes the run leaves behind would become this test's children (not init's), to be found below.
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const fs::path d = scratch_folder("sigterm"), out = d / "out", log = d / "log.txt";
  // The folder holds an earlier run's results: an interrupted run leaves them as they were.
  fs::create_directories(out / "post");
  std::ofstream(out / "post" / "ppv.csv") << "receiver\n";
  std::ofstream(out / roadvib::OutputDir::kManifest) << "post/ppv.csv\n";
  const pid_t pid = start_validation_in_ground_stage(out, log);
  EXPECT_TRUE(children_of(pid).empty()) << "the stages run in validation's own process";
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM) << status << "\n" << roadvib::test::slurp(log);
  errno = 0;
  EXPECT_EQ(::kill(-pid, 0), -1);  // no process of the run's group is left
  EXPECT_EQ(errno, ESRCH);
  EXPECT_TRUE(children_of(::getpid()).empty()) << "a process of the run outlived it";
  for (const auto& p : staging_folders(out)) ADD_FAILURE() << "left behind: " << p;
  EXPECT_EQ(roadvib::test::slurp(out / "post" / "ppv.csv"), "receiver\n");
  EXPECT_FALSE(fs::exists(out / "vehicle"));  // the finished vehicle stage was in the run's staging folder
  const std::string said = roadvib::test::slurp(log);
  EXPECT_NE(said.find("ground_response ... interrupted"), std::string::npos) << said;
  EXPECT_NE(said.find("interrupted by SIGTERM"), std::string::npos) << said;
  fs::remove_all(d);
}

TEST(Interrupt, TheStagingFolderOfAKilledValidationIsRemovedByTheNextRun) {
  const fs::path d = scratch_folder("sigkill"), out = d / "out", log = d / "log.txt";
  const pid_t pid = start_validation_in_ground_stage(out, log);
  ::kill(pid, SIGKILL);  // no chance to clean up
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  EXPECT_TRUE(fs::exists(out / (".partial-" + std::to_string(pid)) / "ground")) << "a killed run leaves its staging folder";
  // The next run into the same folder (a tiny one) removes it and leaves none of its own.
  const std::string tiny = " --direct --fmax-hz 6 --receivers-m 0,8 --duration-s 0.25 --ground-option=--depth-m=10"
                           " --ground-option=--margin-m=3 --ground-option=--y-margin-m=3 --ground-option=--t-start-s=1.6"
                           " --ground-option=--absorbing-layer-m=none --ground-option=--order=4"
                           " --set output.snapshot_every=0 --out ";
  std::string output;
  ASSERT_EQ(roadvib::test::run_capture(std::string(ROADVIB_EXE_validation) + tiny + out.string(), output), 0) << output;
  EXPECT_TRUE(fs::exists(out / "post" / "ppv.csv"));
  for (const auto& p : staging_folders(out)) ADD_FAILURE() << "left behind: " << p;
  fs::remove_all(d);
}

TEST(Interrupt, ValidationStoppedInItsGroundStageLeavesNoProcessAndNoFolder) {
  // The vehicle stage takes under a second; three seconds in, the moving-load run is stepping.
  const auto o = interrupt_program(ROADVIB_EXE_validation, {"--direct"}, SIGTERM, 3000);
  EXPECT_EQ(o.exit_code, 128 + SIGTERM) << o.stderr_text;
  EXPECT_NE(o.stderr_text.find("ground_response ... interrupted"), std::string::npos) << o.stderr_text;
  EXPECT_FALSE(o.out_exists);  // the run's own folder, created by it, goes with it
}

TEST(Interrupt, ValidationStoppedInAnImpulseRunLeavesNoCacheFile) {
  // An empty cache: three seconds in, the first wheel track's impulse run is stepping (the quick case's take
  // about ten seconds each); nothing of it may be left in the cache.
  const fs::path cache = fs::temp_directory_path() / ("roadvib_interrupt_cache_" + std::to_string(::getpid()));
  fs::remove_all(cache);
  const auto o = interrupt_program(ROADVIB_EXE_validation, {"--green-cache", cache.string()}, SIGTERM, 3000);
  EXPECT_EQ(o.exit_code, 128 + SIGTERM) << o.stderr_text;
  EXPECT_NE(o.stderr_text.find("ground_response ... interrupted"), std::string::npos) << o.stderr_text;
  EXPECT_FALSE(o.out_exists);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(cache, ec)) ADD_FAILURE() << "left in the cache: " << e.path();
  fs::remove_all(cache);
}
#endif
