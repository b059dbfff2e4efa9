// Paths in case files: a relative path in a case file (whole-run or stage) is relative to the case file's
// folder, whatever the working directory (on the command line, to the working directory); the resolved cases
// a run writes hold absolute paths, so that --case on them reproduces the run byte for byte from anywhere.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

using namespace roadvib_test;

namespace {

/// A plateau as a profile CSV (x_m, z_m): 54 mm high from 0.4 to 1.3 m.
const char* kBump = "x_m,z_m\n-30,0\n0,0\n0.4,0.054\n1.3,0.054\n1.7,0\n15,0\n";

/// `key = "..."` of a TOML text ("" if absent).
std::string toml_string(const std::string& text, const std::string& key) {
  const auto at = text.find("\n" + key + " = \"");
  if (at == std::string::npos) return {};
  const auto b = at + key.size() + 5;
  return text.substr(b, text.find('"', b) - b);
}

}  // namespace

TEST(CasePaths, WholeRunCaseNamesSiblingFilesAndItsFolder) {
  const auto d = scratch();
  fs::create_directories(d / "cases"), fs::create_directories(d / "elsewhere");
  write_file(d / "cases" / "bump.csv", kBump);
  write_file(d / "cases" / "run.toml", std::string("[obstacle]\ntype = \"csv\"\nprofile_csv = \"bump.csv\"\n") + kTinyGround +
                                           "dir = \"out\"\n");
  std::string output;
  // From another working directory, the case named by a relative path too.
  ASSERT_EQ(run("cd " + (d / "elsewhere").string() + " && " + VALIDATION_EXE + " --case ../cases/run.toml", output), 0)
      << output;
  const fs::path out = d / "cases" / "out";
  ASSERT_TRUE(fs::exists(out / "post" / "ppv.csv")) << output;
  EXPECT_TRUE(fs::is_empty(d / "elsewhere"));
  // Every path of the resolved cases is absolute and final (no staging folder).
  const std::string resolved = slurp(out / "resolved_case.toml");
  EXPECT_EQ(toml_string(resolved, "profile_csv"), (d / "cases" / "bump.csv").string()) << resolved;
  EXPECT_EQ(toml_string(resolved, "dir"), out.string()) << resolved;
  const std::string ground_case = slurp(out / "ground" / "case.toml");
  EXPECT_EQ(toml_string(ground_case, "forces"), (out / "vehicle" / "contact_forces.csv").string()) << ground_case;
  EXPECT_EQ(toml_string(ground_case, "out"), (out / "ground").string()) << ground_case;
  EXPECT_EQ(toml_string(slurp(out / "vehicle" / "resolved_case.toml"), "profile_csv"), (d / "cases" / "bump.csv").string());
  EXPECT_EQ(toml_string(slurp(out / "post" / "resolved_case.toml"), "receivers"), (out / "ground" / "receivers.csv").string());
  for (const char* f : {"resolved_case.toml", "ground/case.toml", "vehicle/resolved_case.toml", "post/resolved_case.toml"})
    EXPECT_EQ(slurp(out / f).find(".partial-"), std::string::npos) << f;
  // The ground stage's case.toml re-run from another folder (the root): the same receivers, byte for byte.
  ASSERT_EQ(run("cd / && " + std::string(GROUND_RESPONSE_EXE) + " --case " + (out / "ground" / "case.toml").string() +
                    " --out " + (d / "ground2").string(),
                output),
            0)
      << output;
  EXPECT_EQ(slurp(d / "ground2" / "receivers.csv"), slurp(out / "ground" / "receivers.csv"));
  // The whole run again from its resolved case, from another folder: the same PPV table.
  ASSERT_EQ(run("cd / && " + std::string(VALIDATION_EXE) + " --case " + (out / "resolved_case.toml").string() + " --out " +
                    (d / "again").string(),
                output),
            0)
      << output;
  EXPECT_EQ(slurp(d / "again" / "post" / "ppv.csv"), slurp(out / "post" / "ppv.csv"));
  EXPECT_EQ(slurp(d / "again" / "vehicle" / "contact_forces.csv"), slurp(out / "vehicle" / "contact_forces.csv"));
  fs::remove_all(d);
}

TEST(CasePaths, StageCaseNamesSiblingFiles) {
  const auto d = scratch();
  fs::create_directories(d / "sub"), fs::create_directories(d / "elsewhere");
  write_file(d / "sub" / "bump.csv", kBump);
  write_file(d / "sub" / "truck.toml", "obstacle = \"csv\"\nprofile_csv = \"bump.csv\"\nout = \"truck\"\n");
  std::string output;
  ASSERT_EQ(run("cd " + (d / "elsewhere").string() + " && " + TRUCK_OVER_BUMP_EXE + " --no-progress --case ../sub/truck.toml",
                output),
            0)
      << output;
  ASSERT_TRUE(fs::exists(d / "sub" / "truck" / "contact_forces.csv")) << output;
  // The ground stage's case beside the forces it names, its output folder beside it too.
  write_file(d / "sub" / "ground.toml", "forces = \"truck/contact_forces.csv\"\nout = \"ground\"\nfmax_hz = 6.0\n"
                                        "receivers_m = \"0,8\"\nduration_s = 0.25\nt_start_s = 1.6\ndepth_m = 10.0\n"
                                        "margin_m = 3.0\ny_margin_m = 3.0\nabsorbing_layer_m = \"none\"\norder = 4\n"
                                        "snapshot_every = 0\n");
  ASSERT_EQ(run("cd " + (d / "elsewhere").string() + " && " + GROUND_RESPONSE_EXE + " --case ../sub/ground.toml", output), 0)
      << output;
  ASSERT_TRUE(fs::exists(d / "sub" / "ground" / "receivers.csv")) << output;
  // Post-processing from a case beside the receivers; its resolved case re-run from the root.
  write_file(d / "sub" / "post.toml", "receivers = \"ground/receivers.csv\"\nout = \"post\"\n");
  ASSERT_EQ(run("cd " + (d / "elsewhere").string() + " && " + POSTPROCESS_EXE + " --case ../sub/post.toml", output), 0)
      << output;
  ASSERT_EQ(run("cd / && " + std::string(POSTPROCESS_EXE) + " --case " + (d / "sub" / "post" / "resolved_case.toml").string() +
                    " --out " + (d / "post2").string(),
                output),
            0)
      << output;
  EXPECT_EQ(slurp(d / "post2" / "ppv.csv"), slurp(d / "sub" / "post" / "ppv.csv"));
  EXPECT_TRUE(fs::is_empty(d / "elsewhere"));
  // A path on the command line stays relative to the working directory.
  ASSERT_EQ(run("cd " + (d / "elsewhere").string() + " && " + POSTPROCESS_EXE + " --case ../sub/post.toml --out here", output),
            0)
      << output;
  EXPECT_TRUE(fs::exists(d / "elsewhere" / "here" / "ppv.csv"));
  fs::remove_all(d);
}
