// The estimate each program prints before its work ("estimate: MB, s (...)") and writes beside its measured
// figures (run.json, vehicle_summary.json, mesh_report.json): the memory within 30 % of the peak the run
// then reaches, at a small and a medium size of every route; the time finite and positive.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "../support/files.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("roadvib_estimates_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

/// Runs `cmd` (it must succeed and print the estimate line) and reads `summary` of its output folder.
json run_and_read(const std::string& cmd, const fs::path& summary) {
  std::string output;
  EXPECT_EQ(roadvib::test::run_capture(cmd, output), 0) << output;
  EXPECT_NE(output.find("estimate: "), std::string::npos) << output;
  const std::string text = roadvib::test::slurp(summary);
  EXPECT_FALSE(text.empty()) << summary;
  return text.empty() ? json() : json::parse(text);
}

/// The estimate of `j` against its measured peak memory, and its time.
void expect_estimate(const json& j, const std::string& what) {
  ASSERT_TRUE(j.contains("estimate")) << what;
  const json& e = j["estimate"];
  const double est = e.value("memory_mb", 0.0), peak = j.value("peak_memory_mb", 0.0);
  std::printf("%s: memory estimate %.1f MB, peak %.1f MB (%+.1f %%); time estimate %.3g s\n", what.c_str(), est, peak,
              100 * (est / peak - 1), e.value("seconds", 0.0));
  ASSERT_GT(peak, 0) << what;
  EXPECT_NEAR(est / peak, 1.0, 0.3) << what;
  const double s = e.value("seconds", -1.0);
  EXPECT_TRUE(std::isfinite(s) && s > 0) << what << ": " << s;
  EXPECT_FALSE(e["memory_parts_mb"].empty()) << what;
  EXPECT_FALSE(e["time_parts_s"].empty()) << what;
}

/// The truck's contact forces, made once per test process.
fs::path forces_file() {
  static const fs::path dir = [] {
    const fs::path d = scratch("vehicle");
    std::string out;
    EXPECT_EQ(roadvib::test::run_capture(std::string(ROADVIB_EXE_truck_over_bump) + " --out " + d.string(), out), 0) << out;
    return d;
  }();
  return dir / "contact_forces.csv";
}

const std::string kTinyGround = " --fmax-hz 6 --duration-s 0.3 --receivers-m 0,8 --depth-m 10 --margin-m 3 --y-margin-m 3 --absorbing-layer-m none --order 4 ";

}  // namespace

TEST(Estimates, LambBoxSmallAndMedium) {
  for (const char* size : {"4", "3"}) {
    const fs::path out = scratch(std::string("lamb_box_") + size);
    const json j = run_and_read(std::string(ROADVIB_EXE_lamb) + " --size-m " + size + " --out " + out.string(), out / "run.json");
    expect_estimate(j, std::string("lamb --mesh box --size-m ") + size);
    fs::remove_all(out);
  }
}

TEST(Estimates, LambHemisphereSmallAndMedium) {
  for (const char* radius : {"8", "10"}) {
    const fs::path out = scratch(std::string("lamb_hemisphere_") + radius);
    const json j = run_and_read(std::string(ROADVIB_EXE_lamb) + " --mesh hemisphere --order 1 --ricker-f0-hz 30 --radius-m " +
                                    radius + " --size-m 1 --receivers-m 2 --duration-s 0.02 --out " + out.string(),
                                out / "run.json");
    expect_estimate(j, std::string("lamb --mesh hemisphere --radius-m ") + radius);
    fs::remove_all(out);
  }
}

TEST(Estimates, GroundResponseDirectSmallAndMedium) {
  const std::pair<const char*, std::string> cases[] = {{"small", kTinyGround}, {"medium", " --fmax-hz 12 --duration-s 0.3 --absorbing-layer-m none --order 4 "}};
  for (const auto& [name, args] : cases) {
    const fs::path out = scratch(std::string("ground_") + name);
    const json j = run_and_read(std::string(ROADVIB_EXE_ground_response) + " --forces " + forces_file().string() + args +
                                    "--out " + out.string(),
                                out / "run.json");
    expect_estimate(j, std::string("ground_response ") + name);
    // The measured figures the estimate is set beside.
    for (const char* k : {"setup_s", "stepping_s", "seconds"}) EXPECT_TRUE(j.contains(k)) << k;
    fs::remove_all(out);
  }
}

TEST(Estimates, GroundResponseGreenComputedAndCached) {
  const fs::path cache = scratch("green_cache");
  for (const char* name : {"computed", "cached"}) {
    const fs::path out = scratch(std::string("green_") + name);
    const json j = run_and_read(std::string(ROADVIB_EXE_ground_response) + " --method green --green-cache " +
                                    cache.string() + " --forces " + forces_file().string() + kTinyGround + "--out " +
                                    out.string(),
                                out / "run.json");
    expect_estimate(j, std::string("ground_response --method green, ") + name);
    const auto& parts = j["estimate"]["time_parts_s"];
    EXPECT_TRUE(parts.contains("convolution")) << parts;
    // Computed: the impulse runs' stepping is estimated; cached: only their reading.
    EXPECT_EQ(parts.contains("stepping"), std::string(name) == "computed") << parts;
    fs::remove_all(out);
  }
  fs::remove_all(cache);
}

TEST(Estimates, MeshGroundSmallAndMedium) {
  const std::pair<const char*, const char*> cases[] = {
      {"small", " --radius-m 10 --interior-size-m 2 --refined-size-m 1 --road-length-m 12 --receiver-max-distance-m 8"},
      {"medium", " --radius-m 15 --interior-size-m 1.5 --refined-size-m 0.6 --road-length-m 20 --receiver-max-distance-m 12"}};
  for (const auto& [name, args] : cases) {
    const fs::path out = scratch(std::string("mesh_") + name);
    const json j = run_and_read(std::string(ROADVIB_EXE_mesh_ground) + args + " --quiet --out " + out.string(),
                                out / "mesh_report.json");
    expect_estimate(j, std::string("mesh_ground ") + name);
    // The counts the estimate is made of, against the mesh's.
    EXPECT_NEAR(j["estimate"]["elements"].get<double>() / j["n_elements"]["total"].get<double>(), 1.0, 0.3) << name;
    EXPECT_NEAR(j["estimate"]["nodes"].get<double>() / j["n_nodes"].get<double>(), 1.0, 0.3) << name;
    fs::remove_all(out);
  }
}

TEST(Estimates, TruckOverBumpAndPostprocess) {
  const fs::path vehicle = forces_file().parent_path();
  expect_estimate(json::parse(roadvib::test::slurp(vehicle / "vehicle_summary.json")), "truck_over_bump");
  const fs::path ground = scratch("post_ground"), post = scratch("post");
  std::string output;
  ASSERT_EQ(roadvib::test::run_capture(std::string(ROADVIB_EXE_ground_response) + " --forces " + forces_file().string() +
                                           kTinyGround + "--out " + ground.string(),
                                       output),
            0)
      << output;
  const json j = run_and_read(std::string(ROADVIB_EXE_postprocess) + " --receivers " + (ground / "receivers.csv").string() +
                                  " --out " + post.string(),
                              post / "run.json");
  expect_estimate(j, "postprocess");
  fs::remove_all(ground), fs::remove_all(post);
}
