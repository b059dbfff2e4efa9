// The generated code of any model is compiled warning-free: the build's compile command of
// generated/roadvib/models/NAME.cpp (compile_commands.json) carries -Wall -Wextra and -Werror, for the
// shipped and the user models alike.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "model_under_test.hpp"

namespace {

namespace fs = std::filesystem;

TEST(GeneratedCode, CompiledWithWarningsAsErrors) {
  const std::string name = roadvib::test::model_under_test().name;
  const fs::path db = fs::path(ROADVIB_BINARY_DIR) / "compile_commands.json";
  std::ifstream f(db);
  ASSERT_TRUE(f) << db << " (CMAKE_EXPORT_COMPILE_COMMANDS is on in the top-level CMakeLists.txt)";
  const auto j = nlohmann::json::parse(f);
  const fs::path src = fs::weakly_canonical(fs::path(ROADVIB_BINARY_DIR) / "generated" / "roadvib" / "models" / (name + ".cpp"));
  int found = 0;
  for (const auto& e : j) {
    if (fs::weakly_canonical(fs::path(e.at("directory").get<std::string>()) / e.at("file").get<std::string>()) != src)
      continue;
    ++found;
    std::string cmd = " ";  // (appends: GCC 12 warns falsely on " " + s + " ")
    cmd += e.at("command").get<std::string>();
    cmd += ' ';
    for (const char* flag : {" -Wall ", " -Wextra ", " -Werror "}) EXPECT_NE(cmd.find(flag), std::string::npos) << flag << cmd;
  }
  EXPECT_EQ(found, 1) << "compile commands of " << src;
}

}  // namespace
