// sensitivity on a very coarse ground: two scenarios and a one-speed sweep, each into its own
// folder; ppv_vs_distance.csv has the documented header and finite, positive values; summary.json has the
// scenarios, the PPV(60)/PPV(30) ratio and the half-sine against trapezoid comparison. The same sweep written as a
// Slurm job array (--slurm) and run here by its run_local.sh (one task per scenario, then --collect) gives the
// same table and comparisons as the run in one process.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_helpers.hpp"

using namespace roadvib_test;

namespace {
const std::string kTinySweep = R"(
[sensitivity]
sweep_speeds_km_h = [60.0]

[[sensitivity.scenarios]]
name = "trapezoid_30kmh"
speed_km_h = 30.0

[[sensitivity.scenarios]]
name = "halfsine_h54mm_30kmh"
speed_km_h = 30.0
obstacle = { type = "half-sine", height_m = 0.054, length_m = 1.7 }
)";
}  // namespace

TEST(Sensitivity, TinyRunWritesTheTableAndTheComparisons) {
  const auto d = scratch();
  const auto c = write_file(d / "case.toml", std::string(kTinyGround) + kTinySweep);
  const auto out = d / "out";
  std::string output;
  ASSERT_EQ(run(std::string(SENSITIVITY_EXE) + " --case " + c.string() + " --out " + out.string(), output), 0) << output;
  for (const char* s : {"scenario 1/3 trapezoid_30kmh", "scenario 2/3 halfsine_h54mm_30kmh", "scenario 3/3 trapezoid_60kmh"})
    EXPECT_NE(output.find(s), std::string::npos) << s << " in\n" << output;
  for (const char* f : {"ppv_vs_distance.csv", "ppv_vs_distance.png", "summary.json", "resolved_case.toml",
                        "trapezoid_30kmh/vehicle/contact_forces.csv", "halfsine_h54mm_30kmh/ground/receivers.csv",
                        "trapezoid_60kmh/post/ppv.csv", "trapezoid_60kmh/resolved_case.toml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::istringstream csv(slurp(out / "ppv_vs_distance.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "distance_m,trapezoid_30kmh_ppv_z_mm_s,halfsine_h54mm_30kmh_ppv_z_mm_s,trapezoid_60kmh_ppv_z_mm_s,"
            "trapezoid_30kmh_ppv_vector_mm_s,halfsine_h54mm_30kmh_ppv_vector_mm_s,trapezoid_60kmh_ppv_vector_mm_s");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::istringstream ls(line);
    std::string f;
    std::getline(ls, f, ',');
    EXPECT_DOUBLE_EQ(std::stod(f), 4.0 * rows);
    for (int c2 = 0; c2 < 6; ++c2) {
      ASSERT_TRUE(std::getline(ls, f, ',')) << line;
      const double v = std::stod(f);
      EXPECT_TRUE(std::isfinite(v) && v > 0) << line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(s["scenarios"].size(), 3u);
  EXPECT_EQ(s["scenarios"]["trapezoid_60kmh"]["ppv_mm_s"]["z"].size(), 3u);
  EXPECT_GT(s["scenarios"]["halfsine_h54mm_30kmh"]["seconds"].get<double>(), 0.0);
  EXPECT_EQ(s["speed_ratio_60_30"]["ratio_ppv_z"].size(), 3u);
  // The median ratio is the median of the per-receiver ratios of the two columns.
  const auto& z30 = s["scenarios"]["trapezoid_30kmh"]["ppv_mm_s"]["z"];
  const auto& z60 = s["scenarios"]["trapezoid_60kmh"]["ppv_mm_s"]["z"];
  std::vector<double> r;
  for (int k = 0; k < 3; ++k) r.push_back(z60[k].get<double>() / z30[k].get<double>());
  std::sort(r.begin(), r.end());
  EXPECT_DOUBLE_EQ(s["speed_ratio_60_30"]["median_ratio_ppv_z"].get<double>(), r[1]);
  ASSERT_EQ(s["shape_comparison"].size(), 1u);
  EXPECT_EQ(s["shape_comparison"][0]["reference"], "trapezoid_30kmh");
  EXPECT_TRUE(s["shape_comparison"][0]["below_reference_at_every_receiver_beyond_2m"].is_boolean());
  EXPECT_TRUE(s["representative_data"].get<bool>());
  fs::remove_all(d);
}

TEST(Sensitivity, JobArrayRunHereEqualsTheRunInOneProcess) {
  const auto d = scratch();
  const auto c = write_file(d / "case.toml", std::string(kTinyGround) + kTinySweep);
  std::string output;
  ASSERT_EQ(run(std::string(SENSITIVITY_EXE) + " --case " + c.string() + " --out " + (d / "one").string(), output), 0)
      << output;
  const auto jobs = d / "jobs";
  ASSERT_EQ(run(std::string(SENSITIVITY_EXE) + " --case " + c.string() + " --slurm " + jobs.string() + " --out " +
                    (d / "array").string(),
                output),
            0)
      << output;
  EXPECT_FALSE(fs::exists(d / "array")) << "--slurm runs nothing";
  EXPECT_EQ(slurp(jobs / "scenarios.txt"), "trapezoid_30kmh\nhalfsine_h54mm_30kmh\ntrapezoid_60kmh\n");
  // The Green's functions (the default route) are computed by the first task alone; the collect step waits.
  const std::string submit = slurp(jobs / "submit.sh");
  EXPECT_NE(submit.find("--array=0 array.sbatch"), std::string::npos) << submit;
  EXPECT_NE(submit.find("--array=1-2 --dependency=afterok:$first"), std::string::npos) << submit;
  EXPECT_NE(submit.find("--dependency=afterok:$rest collect.sbatch"), std::string::npos) << submit;
  EXPECT_NE(slurp(jobs / "array.sbatch").find("#SBATCH --cpus-per-task=2"), std::string::npos);
  ASSERT_EQ(run("bash " + (jobs / "run_local.sh").string(), output), 0) << output;
  for (const char* f : {"runs/trapezoid_30kmh/summary.json", "runs/trapezoid_60kmh/trapezoid_60kmh/post/ppv.csv"})
    EXPECT_TRUE(fs::exists(jobs / f)) << f;
  EXPECT_EQ(slurp(d / "array" / "ppv_vs_distance.csv"), slurp(d / "one" / "ppv_vs_distance.csv"));
  EXPECT_TRUE(fs::exists(d / "array" / "ppv_vs_distance.png"));
  const auto a = nlohmann::json::parse(slurp(d / "array" / "summary.json"));
  const auto o = nlohmann::json::parse(slurp(d / "one" / "summary.json"));
  EXPECT_EQ(a["speed_ratio_60_30"], o["speed_ratio_60_30"]);
  EXPECT_EQ(a["shape_comparison"], o["shape_comparison"]);
  EXPECT_EQ(a["scenarios"]["trapezoid_60kmh"]["ppv_mm_s"], o["scenarios"]["trapezoid_60kmh"]["ppv_mm_s"]);
  // A collect step before its tasks ran names the missing file.
  fs::remove_all(jobs / "runs" / "trapezoid_60kmh");
  EXPECT_NE(run("bash " + (jobs / "collect.sbatch").string(), output), 0);
  EXPECT_NE(output.find("--collect"), std::string::npos) << output;
  EXPECT_NE(output.find("trapezoid_60kmh"), std::string::npos) << output;
  fs::remove_all(d);
}
