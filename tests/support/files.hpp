// Helpers shared by the tests that run the project's programs: read a whole file, run a command quietly or
// capturing its output.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace roadvib::test {

/// The bytes of a file ("" if it cannot be opened).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Runs a shell command with its output discarded; returns std::system's status.
inline int run_quiet(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

/// Runs a shell command with stdout and stderr into `output` (through a log file of this process's own, so
/// that tests running side by side do not share it); returns std::system's status.
inline int run_capture(const std::string& cmd, std::string& output) {
  const auto log = std::filesystem::temp_directory_path() / ("roadvib_test_" + std::to_string(getpid()) + ".log");
  const int rc = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  output = slurp(log);
  std::filesystem::remove(log);
  return rc;
}

}  // namespace roadvib::test
