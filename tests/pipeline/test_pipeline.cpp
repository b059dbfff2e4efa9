// End to end on a tiny model: validation writes every stage's files and summary.json with the
// contract keys; re-running ground_response from its resolved case.toml and postprocess from the ground's
// receivers.csv reproduces the pipeline's files byte for byte; a bad option of a stage is refused before the
// first stage (or, found by the stage only, fails it naming the stage), and nothing is left in the output
// directory; a re-run into the same folder replaces the run before it (no stale snapshots); the stages'
// plausibility warnings (1000 km/h, forces a million times a tyre's) on screen and in summary.json, beside the
// stages' estimates.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "../support/files.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& cmd, std::string& output) { return roadvib::test::run_capture(cmd, output); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

const std::string kTiny =
    " --fmax-hz 6 --receivers-m 0,8 --duration-s 0.25 --ground-option=--depth-m=10 --ground-option=--margin-m=3"
    " --ground-option=--y-margin-m=3 --ground-option=--t-start-s=1.6 --ground-option=--absorbing-layer-m=none"
    " --ground-option=--order=4 ";

}  // namespace

TEST(Pipeline, DirectRunsTheMovingLoadAndWritesTheSnapshots) {
  const fs::path out = fs::temp_directory_path() / ("roadvib_pipeline_direct_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::string output;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + kTiny + " --direct --out " + out.string(), output), 0) << output;
  const auto ground_run = nlohmann::json::parse(slurp(out / "ground" / "run.json"));
  EXPECT_EQ(ground_run["method"], "direct");
  EXPECT_TRUE(fs::exists(out / "ground" / "surface.pvd"));
  EXPECT_NE(output.find("ParaView: ground/surface.pvd"), std::string::npos) << output;
  fs::remove_all(out);
}

TEST(Pipeline, StagesWriteTheirFilesAndRerunAloneExactly) {
  const fs::path out = fs::temp_directory_path() / "roadvib_pipeline_ok";
  fs::remove_all(out);
  std::string output;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + kTiny + " --out " + out.string(), output), 0) << output;
  for (const char* f : {"summary.json", "vehicle/contact_forces.csv", "vehicle/contact_forces.png", "ground/receivers.csv",
                        "ground/case.toml", "post/ppv.csv", "post/ppv_vs_distance.png",
                        "post/velocity_d8m.png", "post/spectra.csv", "post/third_octave.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // The ground step by the Green's functions (the default of validation): no surface snapshots.
  const auto ground_run = nlohmann::json::parse(slurp(out / "ground" / "run.json"));
  EXPECT_EQ(ground_run["method"], "green");
  EXPECT_FALSE(fs::exists(out / "ground" / "surface.pvd"));
  const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
  for (const char* k : {"receivers_m", "ppv_mm_s", "dominant_frequency_hz", "kb_fmax", "peak_dynamic_force_N",
                        "representative_data", "seconds", "peak_memory_mb", "warnings"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["receivers_m"].size(), 2u);
  EXPECT_EQ(s["ppv_mm_s"]["z"].size(), 2u);
  EXPECT_EQ(s["peak_dynamic_force_N"].size(), 2u);
  // The planar truck's four wheels, each half its axle's force.
  ASSERT_EQ(s["peak_dynamic_wheel_force_N"].size(), 4u);
  EXPECT_DOUBLE_EQ(s["peak_dynamic_wheel_force_N"][0].get<double>(), 0.5 * s["peak_dynamic_force_N"][0].get<double>());
  EXPECT_DOUBLE_EQ(s["peak_dynamic_wheel_force_N"][3].get<double>(), 0.5 * s["peak_dynamic_force_N"][1].get<double>());
  EXPECT_TRUE(s["representative_data"].get<bool>());
  EXPECT_GT(s["ppv_mm_s"]["z"][1].get<double>(), 0.0);
  // The ground stage alone, from its resolved case: the same receivers, byte for byte.
  const fs::path g2 = fs::temp_directory_path() / "roadvib_pipeline_ground2";
  fs::remove_all(g2);
  ASSERT_EQ(run(std::string(GROUND_RESPONSE_EXE) + " --case " + (out / "ground" / "case.toml").string() + " --out " +
                    g2.string(),
                output),
            0)
      << output;
  EXPECT_EQ(slurp(g2 / "receivers.csv"), slurp(out / "ground" / "receivers.csv"));
  // Post-processing alone on those receivers: the same PPV table.
  const fs::path p2 = fs::temp_directory_path() / "roadvib_pipeline_post2";
  fs::remove_all(p2);
  ASSERT_EQ(run(std::string(POSTPROCESS_EXE) + " --receivers " + (g2 / "receivers.csv").string() + " --out " + p2.string(),
                output),
            0)
      << output;
  EXPECT_EQ(slurp(p2 / "ppv.csv"), slurp(out / "post" / "ppv.csv"));
  fs::remove_all(out), fs::remove_all(g2), fs::remove_all(p2);
}

TEST(Pipeline, AFailingStageLeavesNothing) {
  const fs::path out = fs::temp_directory_path() / ("roadvib_pipeline_bad_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::string output;
  // A bad ground option is refused before the first stage, naming the option as written.
  EXPECT_EQ(WEXITSTATUS(run(std::string(VALIDATION_EXE) + kTiny + " --ground-option=--patch-width-m=-1 --out " + out.string(), output)), 2);
  EXPECT_NE(output.find("--ground-option=--patch-width-m: must be > 0"), std::string::npos) << output;
  EXPECT_EQ(output.find("stage 1/"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(out));
  // What only the ground stage can find (the force file's reach) fails that stage, naming it and the option.
  EXPECT_EQ(WEXITSTATUS(run(std::string(VALIDATION_EXE) + kTiny + " --ground-option=--green-x-max-m=0.5 --out " + out.string(), output)), 2);
  EXPECT_NE(output.find("--ground-option=--green-x-max-m: 0.5 m is shorter than this run needs"), std::string::npos) << output;
  EXPECT_NE(output.find("(ground_response; log: "), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Pipeline, ARerunReplacesTheRunBeforeIt) {
  const fs::path out = fs::temp_directory_path() / ("roadvib_pipeline_rerun_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::string output;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + kTiny + " --direct --out " + out.string(), output), 0) << output;
  ASSERT_TRUE(fs::exists(out / "ground" / "surface.pvd"));
  ASSERT_FALSE(fs::is_empty(out / "ground" / "snapshots"));
  std::ofstream(out / "notes.txt") << "the user's own file\n";
  // The same folder again, by the Green's functions: no snapshots, and none of the older run's are left.
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + kTiny + " --out " + out.string(), output), 0) << output;
  EXPECT_FALSE(fs::exists(out / "ground" / "surface.pvd"));
  EXPECT_FALSE(fs::exists(out / "ground" / "snapshots"));
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "ground" / "run.json"))["method"], "green");
  EXPECT_EQ(slurp(out / "notes.txt"), "the user's own file\n");  // not a file of a run: kept
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_NE(e.path().filename().string().rfind(".partial-", 0), 0u) << e.path();
  // A re-run of ground and post from this folder's own force file into this folder would remove that file.
  EXPECT_EQ(WEXITSTATUS(run(std::string(VALIDATION_EXE) + kTiny + " --forces " + (out / "vehicle" / "contact_forces.csv").string() +
                    " --out " + out.string(), output)), 2);
  EXPECT_NE(output.find("--out: '" + out.string() + "' holds --forces"), std::string::npos) << output;
  EXPECT_TRUE(fs::exists(out / "vehicle" / "contact_forces.csv"));
  fs::remove_all(out);
}

TEST(Pipeline, PlausibilityWarningsAndEstimatesReachSummaryJsonAndTheScreen) {
  // 1000 km/h: the vehicle step's tyre models and the ground's soil are both far outside their range.
  const fs::path out = fs::temp_directory_path() / ("roadvib_pipeline_1000kmh_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::string output;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) +
                    " --speed-kmh 1000 --fmax-hz 6 --receivers-m 0,8 --duration-s 0.1 --direct --ground-option=--depth-m=10"
                    " --ground-option=--margin-m=3 --ground-option=--y-margin-m=3 --ground-option=--absorbing-layer-m=none"
                    " --ground-option=--order=4 --out " + out.string(),
                output),
            0)
      << output;
  EXPECT_NE(output.find("warning: vehicle: 1000 km/h is beyond the tyre models' range"), std::string::npos) << output;
  EXPECT_NE(output.find("(estimated "), std::string::npos) << output;  // each stage's line beside its estimate
  const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
  std::string warnings;
  for (const auto& w : s["warnings"]) warnings += w.get<std::string>() + "\n";
  EXPECT_NE(warnings.find("vehicle: 1000 km/h is beyond the tyre models' range"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("faster than the soil's slowest shear wave"), std::string::npos) << warnings;
  // The stages' estimates beside the measured seconds and memory.
  for (const char* stage : {"truck_over_bump", "ground_response", "postprocess", "total"}) {
    EXPECT_GT(s["estimate"]["seconds"][stage].get<double>(), 0) << stage;
    EXPECT_GT(s["estimate"]["memory_mb"][stage].get<double>(), 0) << stage;
  }
  // A force file a million times a tyre's, given to the ground and post stages.
  const fs::path big = fs::temp_directory_path() / ("roadvib_pipeline_big_" + std::to_string(::getpid()) + ".csv");
  {
    std::ifstream in(out / "vehicle" / "contact_forces.csv");
    std::ofstream o(big);
    std::string line;
    std::getline(in, line);
    o << line << "\n";
    std::vector<bool> force;
    for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
      b = std::min(line.find(',', a), line.size());
      force.push_back(line.compare(a, 2, "F_") == 0);
    }
    while (std::getline(in, line)) {
      std::size_t c = 0;
      for (std::size_t a = 0, b; a <= line.size(); a = b + 1, ++c) {
        b = std::min(line.find(',', a), line.size());
        const std::string v = line.substr(a, b - a);
        o << (c ? "," : "") << (force[c] ? std::to_string(std::stod(v) * 1e6) : v);
      }
      o << "\n";
    }
  }
  const fs::path out2 = fs::temp_directory_path() / ("roadvib_pipeline_big_out_" + std::to_string(::getpid()));
  fs::remove_all(out2);
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --forces " + big.string() +
                    " --fmax-hz 6 --receivers-m 0,8 --duration-s 0.1 --direct --ground-option=--depth-m=10"
                    " --ground-option=--margin-m=3 --ground-option=--y-margin-m=3 --ground-option=--absorbing-layer-m=none"
                    " --ground-option=--order=4 --out " + out2.string(),
                output),
            0)
      << output;
  const auto s2 = nlohmann::json::parse(slurp(out2 / "summary.json"));
  std::string w2;
  for (const auto& w : s2["warnings"]) w2 += w.get<std::string>() + "\n";
  EXPECT_NE(w2.find("ground: wheel 1: a force of"), std::string::npos) << w2;
  EXPECT_NE(w2.find("beyond any road vehicle's wheel"), std::string::npos) << w2;
  fs::remove_all(out), fs::remove_all(out2), fs::remove(big);
}
