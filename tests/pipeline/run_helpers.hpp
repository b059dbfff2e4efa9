// Helpers of the pipeline tests: run a command line capturing its output, read a file, write a case file,
// and a fresh scratch folder per test (CTest runs tests side by side).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace roadvib_test {

namespace fs = std::filesystem;

/// A scratch folder named after the running test, emptied on creation.
inline fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     (std::string("roadvib_") + info->test_suite_name() + "_" + info->name() + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs `cmd` (stdout and stderr into `output`); returns the exit status (0: success).
inline int run(const std::string& cmd, std::string& output) {
  const fs::path log = fs::temp_directory_path() / ("roadvib_pipeline_test_" + std::to_string(getpid()) + ".log");
  const int rc = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  output.assign(std::istreambuf_iterator<char>(in), {});
  fs::remove(log);
  return rc;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline fs::path write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

/// Ground options of a very coarse, short ground run: 6 Hz, a small box, 0.3 s from when the
/// front axle is 2 m before the obstacle, a short switch-on, the dashpots alone at order 4.
inline const char* kTinyGround = R"(
[ground]
fmax_hz = 6.0
duration_s = 0.3
lead_m = 2.0
ramp_s = 0.1
depth_m = 10.0
margin_m = 3.0
y_margin_m = 3.0
absorbing_layer_m = "none"
order = 4

[receivers]
distances_m = [0.0, 4.0, 8.0]

[output]
snapshot_every = 0
)";

}  // namespace roadvib_test
