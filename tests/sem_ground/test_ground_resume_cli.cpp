// Kill and resume `ground_response`: a moving-load run with --checkpoint-every-s killed part way (SIGKILL:
// nothing runs after the signal; SIGTERM: the run stops itself, keeping a checkpoint of its last step), then
// run again with the same options and --resume OUT.checkpoint, writes a receivers.csv byte-identical to a
// run that was never stopped, and removes the checkpoint folder; the same for an impulse run of the
// Green's-function route, interrupted in an empty cache. A resume with other options, or from a folder
// without checkpoints, is refused naming --resume.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "../support/files.hpp"
#include "../support/process.hpp"

namespace fs = std::filesystem;
using roadvib::test::slurp;

namespace {

fs::path scratch() {
  static const fs::path d = fs::temp_directory_path() / ("roadvib_resume_" + std::to_string(::getpid()));
  return d;
}

fs::path forces_file() {
  static const fs::path f = [] {
    const fs::path d = scratch() / "vehicle";
    fs::remove_all(d);
    std::string out;
    EXPECT_EQ(roadvib::test::run_capture(std::string(TRUCK_EXE) + " --out " + d.string(), out), 0) << out;
    return d / "contact_forces.csv";
  }();
  return f;
}

/// A short moving-load run (8 Hz, two receivers, no snapshots: a few seconds of stepping).
std::vector<std::string> quick_args(const fs::path& out) {
  return {"--forces", forces_file().string(), "--fmax-hz", "8", "--depth-m", "12", "--receivers-m", "0,8",
          "--y-margin-m", "4", "--margin-m", "4", "--absorbing-layer-m", "none", "--order", "4", "--snapshot-every", "0", "--out", out.string()};
}

struct Exit {
  int code = -1;  ///< exit status, or -signal
  std::string output;
};

/// Runs `args`; with sig != 0, sends it once a file "*.ckpt" exists in `watch` (and `after_ms` more).
Exit run_program(std::vector<std::string> args, int sig = 0, const fs::path& watch = {}, int after_ms = 0) {
  const fs::path log = scratch() / ("log_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(scratch());
  const pid_t pid = roadvib::test::spawn_logged(GROUND_RESPONSE_EXE, std::move(args), log);
  if (sig != 0) {
    const auto has_checkpoint = [&] {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(watch, ec))
        if (e.path().extension() == ".ckpt") return true;
      return false;
    };
    int status = 0;
    bool exited = false;
    for (int i = 0; i < 6000 && !has_checkpoint(); ++i) {
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!exited) {
      std::this_thread::sleep_for(std::chrono::milliseconds(after_ms));
      ::kill(pid, sig);
      ::waitpid(pid, &status, 0);
    }
    return {roadvib::test::exit_code(status), slurp(log)};
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {roadvib::test::exit_code(status), slurp(log)};
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

}  // namespace

TEST(GroundResumeCli, KilledRunResumedGivesTheSameReceiversBytes) {
  const fs::path ref = scratch() / "reference", out = scratch() / "killed", ckpt = scratch() / "killed.checkpoint";
  fs::remove_all(ref), fs::remove_all(out), fs::remove_all(ckpt);
  const Exit r = run_program(quick_args(ref));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string expected = slurp(ref / "receivers.csv");
  ASSERT_FALSE(expected.empty());

  for (const int sig : {SIGKILL, SIGTERM}) {
    SCOPED_TRACE(sig == SIGKILL ? "SIGKILL" : "SIGTERM");
    fs::remove_all(out), fs::remove_all(ckpt);
    const Exit k = run_program(with(quick_args(out), {"--checkpoint-every-s", "0.2"}), sig, ckpt, 300);
    ASSERT_EQ(k.code, sig == SIGKILL ? -SIGKILL : 128 + SIGTERM) << "the run ended before the signal:\n" << k.output;
    EXPECT_FALSE(fs::exists(out / "receivers.csv"));
    if (sig == SIGTERM) {
      EXPECT_NE(k.output.find("checkpoint is kept in " + ckpt.string()), std::string::npos) << k.output;
      EXPECT_FALSE(fs::exists(out)) << "the interrupted run's output folder is left";
    }
    ASSERT_TRUE(fs::exists(ckpt)) << k.output;

    const Exit resumed = run_program(with(quick_args(out), {"--checkpoint-every-s", "0.2", "--resume", ckpt.string()}));
    ASSERT_EQ(resumed.code, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("resumed from the checkpoint"), std::string::npos) << resumed.output;
    EXPECT_EQ(slurp(out / "receivers.csv"), expected) << "receivers.csv differs from the uninterrupted run's";
    EXPECT_FALSE(fs::exists(ckpt)) << "the checkpoint folder outlives the run that finished";
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out, ec))
      EXPECT_NE(e.path().filename().string().rfind(".partial-", 0), 0u) << "left: " << e.path();
  }
}

TEST(GroundResumeCli, ResumeOfAnotherRunOrFromAFolderWithoutCheckpointsIsRefused) {
  const fs::path out = scratch() / "other", ckpt = scratch() / "other.checkpoint", empty = scratch() / "empty";
  fs::remove_all(out), fs::remove_all(ckpt), fs::remove_all(empty);
  const Exit k = run_program(with(quick_args(out), {"--checkpoint-every-s", "0.2"}), SIGTERM, ckpt, 0);
  ASSERT_EQ(k.code, 128 + SIGTERM) << k.output;
  const Exit other = run_program(with(quick_args(out), {"--ramp-s", "0.4", "--resume", ckpt.string()}));
  EXPECT_EQ(other.code, 2) << other.output;
  EXPECT_NE(other.output.find("--resume"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("ramp_s = 0.4"), std::string::npos) << other.output;  // the first difference
  EXPECT_FALSE(fs::exists(out));
  fs::create_directories(empty);
  const Exit none = run_program(with(quick_args(out), {"--resume", empty.string()}));
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_NE(none.output.find("holds no checkpoint"), std::string::npos) << none.output;
  const Exit missing = run_program(with(quick_args(out), {"--resume", (scratch() / "nowhere").string()}));
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("no checkpoint folder"), std::string::npos) << missing.output;
  fs::remove_all(ckpt), fs::remove_all(empty);
}

TEST(GroundResumeCli, InterruptedImpulseRunResumedGivesTheSameReceiversBytes) {
  const fs::path ref = scratch() / "green_ref", out = scratch() / "green", ckpt = scratch() / "green.checkpoint";
  const fs::path cache_ref = scratch() / "cache_ref", cache = scratch() / "cache";
  for (const auto& p : {ref, out, ckpt, cache_ref, cache}) fs::remove_all(p);
  const auto green = [&](const fs::path& o, const fs::path& c) {
    return with(quick_args(o), {"--method", "green", "--green-cache", c.string()});
  };
  const Exit r = run_program(green(ref, cache_ref));
  ASSERT_EQ(r.code, 0) << r.output;
  const Exit k = run_program(with(green(out, cache), {"--checkpoint-every-s", "0.2"}), SIGTERM, ckpt, 300);
  ASSERT_EQ(k.code, 128 + SIGTERM) << "the run ended before the signal:\n" << k.output;
  const Exit resumed = run_program(with(green(out, cache), {"--resume", ckpt.string()}));
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resumed from the checkpoint"), std::string::npos) << resumed.output;
  EXPECT_EQ(slurp(out / "receivers.csv"), slurp(ref / "receivers.csv"));
  EXPECT_FALSE(fs::exists(ckpt));
  fs::remove_all(scratch());
}
