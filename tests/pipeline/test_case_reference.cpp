// The case-file reference in docs/ is the one the schemas generate (regenerate it with the target
// case_reference_doc), and --dry-run prints each stage as its equivalent stage command with the case's values.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

using namespace roadvib_test;

TEST(CaseReference, DocumentIsCurrent) {
  std::string generated;
  ASSERT_EQ(run(std::string(CASE_REFERENCE_EXE), generated), 0) << generated;
#ifndef ROADVIB_WITH_USER_MODELS
  // The `model` key's help lists the models of the build: a description added to models/ changes it.
  EXPECT_EQ(slurp(fs::path(ROADVIB_SOURCE_DIR) / "docs" / "case-reference.md"), generated)
      << "docs/case-reference.md is stale: cmake --build --preset default --target case_reference_doc";
#endif
  for (const char* k : {"| `fmax_hz` |", "| `speed_km_h` |", "`[vehicle.parameters]`", "| `highpass_hz` |", "### ground_response"})
    EXPECT_NE(generated.find(k), std::string::npos) << k;
}

TEST(CaseReference, DryRunPrintsTheEquivalentStageCommands) {
  std::string out;
  ASSERT_EQ(run(std::string(VALIDATION_EXE) + " --dry-run --speed-kmh 45 --fmax-hz 12 --ground-option=--depth-m=11"
                                             " --set post.highpass_hz=2 --out /nonexistent/dir",
                out),
            0)
      << out;
  EXPECT_NE(out.find("truck_over_bump --out=DIR/vehicle"), std::string::npos) << out;
  EXPECT_NE(out.find("--speed-kmh=45"), std::string::npos) << out;
  EXPECT_NE(out.find("ground_response --forces=DIR/vehicle/contact_forces.csv"), std::string::npos) << out;
  EXPECT_NE(out.find("--fmax-hz=12"), std::string::npos) << out;
  EXPECT_NE(out.find("--depth-m=11"), std::string::npos) << out;
  EXPECT_NE(out.find("postprocess --receivers=DIR/ground/receivers.csv --out=DIR/post --highpass-hz=2"), std::string::npos)
      << out;
  EXPECT_NE(run(std::string(VALIDATION_EXE) + " --dry-run --ground-option=--no-such-key=1 --out /tmp/x", out), 0);
  EXPECT_NE(out.find("ground_response has no option --no-such-key"), std::string::npos) << out;
}
