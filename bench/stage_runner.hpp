// Runs one stage executable of the pipeline (truck_over_bump, ground_response, postprocess) as a child
// process, with its log to a file, and measures its wall time and peak memory (wait4 rusage).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace roadvib::pipeline {

struct StageRun {
  std::string name;
  int exit_code = 0;
  double seconds = 0, peak_memory_mb = 0;
  double cpu_seconds = 0;  // user + system time of the stage (wall time on a shared machine is longer)
};

/// The directory of this executable (the stages are its siblings in build/*/examples).
std::filesystem::path executable_dir();

/// Runs `exe args...` with stdout+stderr appended to `log`; `tick` (if set) is called about once a second
/// with the elapsed seconds while the stage runs (for a progress line).
StageRun run_stage(const std::string& name, const std::filesystem::path& exe, const std::vector<std::string>& args,
                   const std::filesystem::path& log, const std::function<void(double)>& tick = {});

}  // namespace roadvib::pipeline
