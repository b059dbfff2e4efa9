// The whole-run case file of validation: an unknown key, a wrong type, a misspelt unit, a bad layer,
// an unknown model parameter, a missing force file of a stage re-run and an unwritable output directory are
// errors naming the file, line and item, with a non-zero exit and nothing written; the command line overrides
// the case; the shipped cases parse.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

using namespace roadvib_test;

namespace {

/// Runs validation on a case with `text`; expects failure with `expected` in its output and no output folder.
void expect_case_error(const std::string& text, const std::string& expected) {
  const auto d = scratch();
  const auto c = write_file(d / "case.toml", text);
  const auto out = d / "out";
  std::string output;
  EXPECT_NE(run(std::string(VALIDATION_EXE) + " --case " + c.string() + " --out " + out.string(), output), 0) << output;
  EXPECT_NE(output.find(expected), std::string::npos) << "expected '" << expected << "' in:\n" << output;
  EXPECT_FALSE(fs::exists(out)) << "a failed run left " << out;
  fs::remove_all(d);
}

}  // namespace

TEST(CaseFile, UnknownKeyNamesFileLineAndSuggestion) {
  expect_case_error("speed_km_h = 30.0\n[ground]\nfmax_hzz = 6.0\n",
                    "case.toml:3: ground.fmax_hzz: unknown key in [ground] (did you mean 'fmax_hz'?)");
  expect_case_error("[grund]\nfmax_hz = 6.0\n", "case.toml:1: grund: unknown key at the top level (did you mean 'ground'?)");
}

TEST(CaseFile, MisspeltUnitIsAnUnknownKey) {
  expect_case_error("\nspeed_kmh = 30.0\n", "case.toml:2: speed_kmh: unknown key at the top level (did you mean 'speed_km_h'?)");
  expect_case_error("[obstacle]\nheight_mm = 54\n", "case.toml:2: obstacle.height_mm: unknown key in [obstacle] (did you mean 'height_m'?)");
}

TEST(CaseFile, WrongTypeNamesFileAndLine) {
  expect_case_error("[ground]\n\nfmax_hz = \"fast\"\n", "case.toml:3: ground.fmax_hz: expected a number");
  expect_case_error("[ground]\norder = 4.5\n", "case.toml:2: ground.order: expected an integer");
  expect_case_error("[vehicle]\ntyre = 1\n", "case.toml:2: vehicle.tyre: expected a string");
  expect_case_error("[receivers]\ndistances_m = 8\n", "case.toml:2: receivers.distances_m: expected an array");
}

TEST(CaseFile, BadLayersNameTheLayer) {
  expect_case_error("[[soil.layers]]\nthickness_m = 3.0\ncs_m_s = 200.0\ncp_m_s = 400.0\nrho_kg_m3 = 1900.0\neta = 0.05\n",
                    "case.toml:1: soil.layers 1: the last soil layer is the half-space: thickness_m = inf");
  expect_case_error("[[road.layers]]\nthickness_m = 0.1\nE_Pa = 5e9\ncs_m_s = 100.0\nnu = 0.3\nrho_kg_m3 = 2300.0\n",
                    "case.toml:1: road.layers 1: give either cs_m_s and cp_m_s, or E_Pa and nu");
  expect_case_error("[[road.layers]]\nthickness_m = 0.1\nE_Pa = 5e9\nnu = 0.3\nrho_kg_m3 = 2300.0\neta = 0.1\n",
                    "case.toml:6: road.layers 1.eta: the road layers are undamped");
}

TEST(CaseFile, UnknownModelParameterNamesTheLine) {
  expect_case_error("[vehicle.parameters]\nk_susp2_N_m = 7e5\nk_bogus_N_m = 1.0\n",
                    "case.toml:3: vehicle.parameters.k_bogus_N_m: 'k_bogus_N_m' is not a parameter of the model truck_2d");
}

TEST(CaseFile, MissingForceFileOfAReRun) {
  expect_case_error("[vehicle]\ncontact_forces_csv = \"no_such_run/contact_forces.csv\"\n",
                    "case.toml:2: vehicle.contact_forces_csv: no such file");
}

TEST(CaseFile, UnwritableOutputDirectoryNamesTheItem) {
  const auto d = scratch();
  const auto blocker = write_file(d / "a_file", "not a directory\n");
  const auto c = write_file(d / "case.toml", "[output]\ndir = \"" + (blocker / "out").string() + "\"\n");
  std::string output;
  EXPECT_NE(run(std::string(VALIDATION_EXE) + " --case " + c.string(), output), 0) << output;
  EXPECT_NE(output.find("case.toml:2: output.dir: cannot create output directory"), std::string::npos) << output;
  EXPECT_EQ(slurp(blocker), "not a directory\n");
  // From the command line the error names the option.
  EXPECT_NE(run(std::string(VALIDATION_EXE) + " --case " + c.string() + " --out " + (blocker / "x").string(), output), 0);
  EXPECT_NE(output.find("--out: cannot create output directory"), std::string::npos) << output;
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 2);  // the case and the file only
  fs::remove_all(d);
}

TEST(CaseFile, CommandLineOverridesTheCase) {
  const auto d = scratch();
  const auto c = write_file(d / "case.toml", "speed_km_h = 40.0\n[ground]\nfmax_hz = 6.0\ndepth_m = 10.0\n");
  std::string output;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --case " + c.string() + " --dry-run", output), 0) << output;
  EXPECT_NE(output.find("--speed-kmh=40 "), std::string::npos) << output;
  EXPECT_NE(output.find("--fmax-hz=6 "), std::string::npos) << output;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --case " + c.string() +
                    " --dry-run --speed-kmh 55 --set ground.depth_m=12 --param k_susp2_N_m=7e5 --out X",
                output),
            0)
      << output;
  EXPECT_NE(output.find("--speed-kmh=55 "), std::string::npos) << output;
  EXPECT_EQ(output.find("--speed-kmh=40"), std::string::npos) << output;
  EXPECT_NE(output.find("--depth-m=12 "), std::string::npos) << output;
  EXPECT_NE(output.find("--param k_susp2_N_m=700000"), std::string::npos) << output;
  // --full: the paper's resolution unless --fmax-hz says otherwise.
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --case " + c.string() + " --dry-run --full", output), 0) << output;
  EXPECT_NE(output.find("--fmax-hz=50 "), std::string::npos) << output;
  fs::remove_all(d);
}

TEST(CaseFile, ShippedCasesParse) {
  for (const char* f : {"validation.toml", "validation_full.toml", "sensitivity.toml"}) {
    std::string output;
    const std::string exe = std::string(f) == "sensitivity.toml" ? SENSITIVITY_EXE : VALIDATION_EXE;
    EXPECT_EQ(run(exe + " --dry-run --case " + std::string(ROADVIB_SOURCE_DIR) + "/examples/cases/" + f, output), 0)
        << f << ":\n" << output;
  }
}
