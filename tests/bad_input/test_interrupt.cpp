// Interrupts: a long `lamb` run sent SIGINT (then one sent SIGTERM), and `validation` sent SIGTERM in its
// ground stage, stop within a second, with exit code
// 128 + the signal, the message naming the signal, and no output folder left behind; the staging folders that
// dead runs left are removed by the next run into the same folder.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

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
  args.insert(args.begin(), exe);
  args.push_back("--out"), args.push_back(out.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::dup2(fd, 1);
    ::execv(exe, argv.data());
    ::_exit(127);
  }
  for (int i = 0; i < 600 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  const auto t0 = std::chrono::steady_clock::now();
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  Outcome o;
  o.seconds_after_signal = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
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
