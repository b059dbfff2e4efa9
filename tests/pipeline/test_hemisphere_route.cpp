// The whole-run case on the hexahedral hemisphere: [ground] route = "hemisphere" builds the hemisphere into
// OUT/mesh and runs the ground stage on it (run.json names the route; the resolved case reruns to the same
// receivers.csv byte for byte); route = "hemisphere" with method = "green" and a sphere too small for the road's
// core are refused naming the key before any stage runs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_helpers.hpp"

using namespace roadvib_test;

namespace {

const std::string kCoarse =
    " --set ground.route=hemisphere --set ground.hemisphere_radius_m=40 --set ground.fmax_hz=8 --set ground.duration_s=0.6 ";

}  // namespace

TEST(HemisphereRoute, WholeRunBuildsTheMeshAndReruns) {
  const fs::path d = scratch();
  std::string out;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + kCoarse + " --out " + (d / "run").string(), out), 0) << out;
  EXPECT_TRUE(fs::exists(d / "run" / "mesh" / "hex_mesh.json"));
  const auto j = nlohmann::json::parse(slurp(d / "run" / "ground" / "run.json"));
  EXPECT_EQ(j.at("route"), "hemisphere");
  EXPECT_EQ(j.at("method"), "direct");
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --case " + (d / "run" / "resolved_case.toml").string() + " --out " +
                    (d / "again").string(),
                out),
            0)
      << out;
  EXPECT_EQ(slurp(d / "run" / "ground" / "receivers.csv"), slurp(d / "again" / "ground" / "receivers.csv"));
  fs::remove_all(d);
}

TEST(HemisphereRoute, RefusedBeforeAnyStage) {
  const fs::path d = scratch();
  const std::pair<std::string, std::string> cases[] = {
      {kCoarse + " --set ground.method=green", "ground.method"},
      {" --set ground.route=hemisphere --set ground.hemisphere_radius_m=20 --set ground.fmax_hz=8", "ground.hemisphere_radius_m"},
      {" --set ground.route=sphere", "ground.route"},
  };
  for (const auto& [args, key] : cases) {
    std::string out;
    EXPECT_NE(run(std::string(VALIDATION_EXE) + args + " --out " + (d / "run").string(), out), 0) << args;
    EXPECT_NE(out.find(key), std::string::npos) << args << ": " << out;
    EXPECT_EQ(out.find(": truck_over_bump ..."), std::string::npos) << args << ": " << out;
    EXPECT_FALSE(fs::exists(d / "run")) << args;
  }
  fs::remove_all(d);
}
