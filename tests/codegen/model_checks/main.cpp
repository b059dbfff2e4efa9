// main of test_model_checks: GoogleTest's options, then --model NAME --generator PATH.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "model_under_test.hpp"

namespace roadvib::test {

namespace {
ModelUnderTest g_model;
}

const ModelUnderTest& model_under_test() { return g_model; }

}  // namespace roadvib::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);  // removes the --gtest_* options
  auto& m = roadvib::test::g_model;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--model" || a == "--generator") && i + 1 < argc) {
      (a == "--model" ? m.name : m.generator) = argv[++i];
    } else {
      std::fprintf(stderr, "test_model_checks: unknown argument '%s' (expected --model NAME --generator PATH)\n", a.c_str());
      return 2;
    }
  }
  if (m.name.empty() || m.generator.empty()) {
    std::fprintf(stderr, "test_model_checks: --model NAME and --generator PATH are required\n");
    return 2;
  }
  return RUN_ALL_TESTS();
}
