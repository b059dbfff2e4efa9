// Checkpoints of a ground run (sem::run_ground_loaded with a CheckpointPolicy) on the small ground model with
// its road (local time stepping), band-limited damping, block-mean records and surface snapshots: a run
// interrupted part way (its load throws Interrupted, as a signal seen there would) keeps a checkpoint of its
// last whole step, and resumed from it records exactly the same series and writes the same snapshot files as
// a run that was never stopped; a complete run's checkpoint resumes to the same records at once; a checkpoint of another run and a
// damaged one, or one of the earlier format, are refused naming --resume.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "../support/input_errors.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/interrupt.hpp"
#include "roadvib/sem/ground_run.hpp"
#include "roadvib/sem/moving_load.hpp"
#include "small_ground.hpp"

using namespace roadvib;
using namespace roadvib::sem;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kSteps = 240;

fs::path scratch(const std::string& name) {
  const auto* t = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::path(ROADVIB_BINARY_DIR) / "test_scratch" / "sem_run_checkpoint" / t->name() / name;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct RunSetup {
  GroundModel model;
  GroundRunCase c;
  std::vector<std::pair<std::size_t, double>> patch;
};

RunSetup make_setup() {
  GroundModelSpec s = test::small_ground_spec(true, 0.0);
  s.x_min_m = -4, s.x_max_m = 4, s.y_min_m = -4, s.y_max_m = 4, s.depth_m = 3;
  s.order = 3;
  RunSetup st{build_ground_model(s), {}, {}};
  add_patch_forces(st.model.box, -0.1, 0.1, -0.1, 0.1, 1.0, st.patch);
  st.c.damping_cutoff_hz = 60;  // band-limited damping: its low-passed velocity is state too
  st.c.steps = plan_ground_steps(st.model, 0, true, st.c.damping_cutoff_hz);
  EXPECT_GT(st.c.steps.substeps, 1);  // the road's elements take substeps
  st.c.dt_s = st.c.steps.dt_s;
  st.c.duration_s = double(kSteps - 1) * st.c.dt_s;
  st.c.ramp_s = 0.05, st.c.record_block = 3, st.c.snapshot_every = 25, st.c.progress = false;
  st.c.receivers = {{"d0m", {0.0, 0.0, st.model.surface_z_m(0.0)}}, {"d3m", {1.0, -3.0, st.model.surface_z_m(-3.0)}}};
  return st;
}

/// Runs into `out` (committed); the load throws Interrupted at step `stop_at` (0: never).
GroundRunResult run(const RunSetup& st, const GroundRunCase& c, const fs::path& out, std::size_t stop_at) {
  OutputDir dir(out);
  const double dt = c.steps.dt_s;
  std::ostringstream log;
  auto res = run_ground_loaded(
      st.model,
      [&](double t, std::vector<std::pair<std::size_t, double>>& f) {
        if (stop_at > 0 && t >= (double(stop_at) - 0.5) * dt) throw Interrupted(SIGTERM);
        const double a = -5e4 * std::sin(2 * 3.14159265358979 * 25 * t);
        for (const auto& [dof, v] : st.patch) f.emplace_back(dof, a * v);
      },
      c, log, &dir);
  dir.commit();
  return res;
}

}  // namespace

TEST(RunCheckpoint, ARunStoppedAndResumedRecordsExactlyWhatAnUnstoppedRunRecords) {
  const RunSetup st = make_setup();
  fs::remove_all(scratch(""));
  const auto ref = run(st, st.c, scratch("reference"), 0);
  ASSERT_EQ(ref.recorder.t_s().size(), kSteps / 3);

  GroundRunCase c = st.c;
  c.checkpoint.file = scratch("ckpt") / "run.ckpt";
  c.checkpoint.key = "test run\n";
  EXPECT_THROW(run(st, c, scratch("resumed"), 150), Interrupted);  // steps 0 to 149 ran
  ASSERT_TRUE(fs::exists(c.checkpoint.file));
  EXPECT_FALSE(fs::exists(scratch("resumed") / "surface.pvd"));

  c.checkpoint.resume = true;
  const auto res = run(st, c, scratch("resumed"), 0);
  EXPECT_EQ(res.resumed_step, 150u);
  ASSERT_EQ(res.recorder.t_s(), ref.recorder.t_s());
  for (std::size_t q = 0; q < ref.recorder.data().size(); ++q)
    EXPECT_EQ(res.recorder.data()[q], ref.recorder.data()[q]) << "series " << q;  // bit for bit
  // The snapshots before the stop (kept by the checkpoint) and after it, and the collection, as the reference's.
  ASSERT_EQ(bytes_of(scratch("resumed") / "surface.pvd"), bytes_of(scratch("reference") / "surface.pvd"));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(scratch("reference") / "snapshots")) {
    ++files;
    EXPECT_EQ(bytes_of(scratch("resumed") / "snapshots" / e.path().filename()), bytes_of(e.path())) << e.path();
  }
  EXPECT_EQ(files, (kSteps + 24) / 25);

  // The final checkpoint holds the records only: resuming from it gives the same records without a step.
  const auto again = run(st, c, scratch("again"), 1);  // a step would throw
  EXPECT_EQ(again.resumed_step, kSteps);
  EXPECT_EQ(again.recorder.data(), ref.recorder.data());
  remove_checkpoint(c.checkpoint);
  EXPECT_FALSE(fs::exists(c.checkpoint.file));
  fs::remove_all(scratch(""));
}

TEST(RunCheckpoint, ACheckpointOfAnotherRunOrADamagedOneIsRefused) {
  const RunSetup st = make_setup();
  fs::remove_all(scratch(""));
  GroundRunCase c = st.c;
  c.snapshot_every = 0;
  c.checkpoint.file = scratch("ckpt") / "run.ckpt";
  c.checkpoint.key = "speed_kmh = 30\nfmax_hz = 8\n";
  EXPECT_THROW(run(st, c, scratch("a"), 100), Interrupted);
  c.checkpoint.resume = true;
  GroundRunCase other = c;
  other.checkpoint.key = "speed_kmh = 30\nfmax_hz = 10\n";
  const std::string another = roadvib::test::input_error([&] { run(st, other, scratch("b"), 0); }).what();
  EXPECT_NE(another.find("--resume"), std::string::npos) << another;
  EXPECT_NE(another.find("'fmax_hz = 8' where this run has 'fmax_hz = 10'"), std::string::npos) << another;
  // One byte changed in the middle of the state: the checksum catches it.
  {
    std::fstream f(c.checkpoint.file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(fs::file_size(c.checkpoint.file) / 2));
    f.put('\x5a');
  }
  const std::string damaged = roadvib::test::input_error([&] { run(st, c, scratch("c"), 0); }).what();
  EXPECT_NE(damaged.find("--resume"), std::string::npos) << damaged;
  EXPECT_NE(damaged.find("damaged"), std::string::npos) << damaged;
  // A checkpoint of the earlier format (one low-pass stage of the damping): refused as such, not as damaged.
  {
    std::fstream f(c.checkpoint.file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(0);
    f << "roadvib-checkpoint-1\n";
  }
  const std::string older = roadvib::test::input_error([&] { run(st, c, scratch("d"), 0); }).what();
  EXPECT_NE(older.find("--resume"), std::string::npos) << older;
  EXPECT_NE(older.find("older roadvib"), std::string::npos) << older;
  fs::remove_all(scratch(""));
}
