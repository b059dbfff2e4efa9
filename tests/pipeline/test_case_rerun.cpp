// The whole-run case end to end on a tiny ground: validation writes resolved_case.toml (every
// default filled in, with the program version) and --case on it reproduces the run byte for byte; the
// shipped validation.toml is the default run; a re-run from the vehicle stage's contact_forces.csv gives the
// same results; summary.json holds the DIN 4150-3 guideline values beside the free-field PPV.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_helpers.hpp"

using namespace roadvib_test;

TEST(CaseRerun, ResolvedCaseReproducesTheRun) {
  const auto d = scratch();
  const auto c = write_file(d / "case.toml", std::string("speed_km_h = 30.0\n[obstacle]\ntype = \"trapezoid\"\n") + kTinyGround);
  std::string output;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --case " + c.string() + " --out " + (d / "a").string(), output), 0) << output;
  const std::string resolved = slurp(d / "a" / "resolved_case.toml");
  EXPECT_NE(resolved.find("roadvib_version = \"" ROADVIB_VERSION "\""), std::string::npos) << resolved;
  for (const char* key : {"\n[[soil.layers]]\n", "\nthickness_m = inf\n", "\n[[road.layers]]\n", "\nfmax_hz = 6.0\n",
                          "\nhighpass_hz = 1.0\n", "\ntyre = \"disc\"\n", "\ndistances_m = \"0,4,8\"\n"})
    EXPECT_NE(resolved.find(key), std::string::npos) << key << " missing from\n" << resolved;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --case " + (d / "a" / "resolved_case.toml").string() + " --out " +
                    (d / "b").string(),
                output),
            0)
      << output;
  for (const char* f : {"vehicle/contact_forces.csv", "ground/receivers.csv", "post/ppv.csv"})
    EXPECT_EQ(slurp(d / "a" / f), slurp(d / "b" / f)) << f;
  std::string again = slurp(d / "b" / "resolved_case.toml");
  const auto at = again.find((d / "b").string());
  ASSERT_NE(at, std::string::npos);
  again.replace(at, (d / "b").string().size(), (d / "a").string());
  EXPECT_EQ(again, resolved);
  // Free-field PPV with the DIN 4150-3 guideline values (at foundations) beside it.
  const auto s = nlohmann::json::parse(slurp(d / "a" / "summary.json"));
  ASSERT_TRUE(s.contains("din4150_3_guideline_mm_s"));
  EXPECT_NE(s["ppv_location"].get<std::string>().find("free field"), std::string::npos);
  const auto& g = s["din4150_3_guideline_mm_s"];
  EXPECT_NE(g["location"].get<std::string>().find("foundations"), std::string::npos);
  for (const char* cls : {"commercial/industrial", "dwellings", "sensitive"}) EXPECT_EQ(g[cls].size(), 3u) << cls;
  fs::remove_all(d);
}

TEST(CaseRerun, ShippedValidationCaseIsTheDefaultRunAndForcesReRun) {
  const auto d = scratch();
  const auto tiny = write_file(d / "tiny.toml", kTinyGround);
  const std::string overrides = " --set ground.fmax_hz=6 --set ground.duration_s=0.3 --set ground.lead_m=2"
                                " --set ground.ramp_s=0.1 --set ground.depth_m=10 --set ground.margin_m=3"
                                " --set ground.y_margin_m=3 --set ground.absorbing_layer_m=none --set ground.order=4"
                                " --receivers-m 0,4,8 --set output.snapshot_every=0";
  std::string output;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --case " + std::string(ROADVIB_SOURCE_DIR) +
                    "/examples/cases/validation.toml" + overrides + " --out " + (d / "shipped").string(),
                output),
            0)
      << output;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + overrides + " --out " + (d / "default").string(), output), 0) << output;
  EXPECT_EQ(slurp(d / "shipped" / "post" / "ppv.csv"), slurp(d / "default" / "post" / "ppv.csv"));
  EXPECT_EQ(slurp(d / "shipped" / "vehicle" / "contact_forces.csv"), slurp(d / "default" / "vehicle" / "contact_forces.csv"));
  // Ground and post again from the vehicle stage's force file (no vehicle step).
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --case " + tiny.string() + " --forces " +
                    (d / "default" / "vehicle" / "contact_forces.csv").string() + " --out " + (d / "rerun").string(),
                output),
            0)
      << output;
  EXPECT_NE(output.find("stage 2/2: postprocess"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(d / "rerun" / "vehicle" / "contact_forces.csv"));
  EXPECT_EQ(slurp(d / "rerun" / "post" / "ppv.csv"), slurp(d / "default" / "post" / "ppv.csv"));
  fs::remove_all(d);
}
