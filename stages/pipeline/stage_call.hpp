// Runs one stage of the pipeline in this process: its output (stdout and stderr) appended to the run's log,
// an elapsed-time progress line on the terminal, and its wall time, CPU time and peak memory. In one process
// the peak resident size is a high-water mark: it is reset before each stage (Linux /proc/self/clear_refs,
// value 5), so each stage reports its own peak (the process's resident size while it ran, the earlier
// stages' freed memory excluded); where the reset is refused the stage's growth of the mark is reported.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace roadvib::pipeline {

struct StageRun {
  std::string name;
  int exit_code = 0;
  double seconds = 0, peak_memory_mb = 0;
  double cpu_seconds = 0;       // user + system time of the process while the stage ran
  bool peak_is_growth = false;  // the high-water mark could not be reset: peak_memory_mb is its growth
};

/// Runs `body` with its output appended to `log`. `progress` is the line shown on a terminal while it runs
/// (the elapsed seconds are appended). A failure is rethrown naming the stage, after the end of its log is
/// printed to stderr: an InputError with its file, line and item, the stage's name and the log added to its
/// message; anything else as std::runtime_error.
StageRun call_stage(const std::string& name, const std::filesystem::path& log, const std::string& progress,
                    const std::function<void()>& body);

}  // namespace roadvib::pipeline
