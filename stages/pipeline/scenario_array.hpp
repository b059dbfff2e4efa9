// A sweep's scenarios as a job array for a cluster scheduler (Slurm), and the same run here: one task per
// scenario, each the sweep's own program restricted to that scenario (--scenarios NAME) into DIR/runs/NAME/,
// then a collect step (the program with --collect DIR) that assembles the tables and plots from the tasks'
// summaries. Where the scenarios share a cache that the first run fills (the Green's functions of the
// wheel tracks), the first task runs alone and the others wait for it.
// Files: DIR/scenarios.txt (one name per line, the plan's order), DIR/task.sh INDEX (one scenario; under Slurm
// the index is SLURM_ARRAY_TASK_ID), DIR/array.sbatch, DIR/collect.sbatch, DIR/submit.sh (sbatch with the
// dependencies), DIR/run_local.sh (every task in turn, then the collect step, on this machine).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline_run.hpp"

namespace roadvib::pipeline {

struct ScenarioArray {
  std::filesystem::path dir;                ///< the scripts and runs/ (made absolute)
  std::vector<std::string> scenarios;       ///< names, in the plan's order
  std::vector<std::string> task_command;    ///< program and arguments of one task, without --scenarios and --out
  std::vector<std::string> collect_command; ///< program and arguments of the collect step, without --collect
  std::filesystem::path workdir;            ///< where the commands were given (their relative paths)
  bool first_fills_cache = false;           ///< the first task runs alone before the others
  int cpus_per_task = 2;
  std::string job_name = "roadvib";
};

/// Writes the files above (InputError("--slurm") when DIR cannot be written).
void write_scenario_array(const ScenarioArray& a);

/// One scenario's results as its task wrote them (DIR/runs/NAME/summary.json): InputError("--collect") naming
/// the file when it is missing or holds no such scenario.
PipelineResult read_scenario_result(const std::filesystem::path& run_dir, const std::string& name);

/// Text for a POSIX shell: the argument in single quotes.
std::string shell_quote(const std::string& arg);

}  // namespace roadvib::pipeline
