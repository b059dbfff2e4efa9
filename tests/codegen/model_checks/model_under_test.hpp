// The model the generic per-model checks run on: its name and its generator, from the command line
// (`test_model_checks --model NAME --generator PATH [gtest options]`, registered once per discovered model).
#pragma once

#include <string>

namespace roadvib::test {

struct ModelUnderTest {
  std::string name;       // the registry's name (= the description's file name)
  std::string generator;  // gen_NAME
};

const ModelUnderTest& model_under_test();

}  // namespace roadvib::test
