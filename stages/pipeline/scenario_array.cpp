// A sweep's scenarios as a Slurm job array and a local run of the same (see scenario_array.hpp).
#include "scenario_array.hpp"

#include <fmt/format.h>
#include <fstream>
#include <limits>

#include "roadvib/common/error.hpp"

namespace roadvib::pipeline {

namespace fs = std::filesystem;
using nlohmann::json;

std::string shell_quote(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

namespace {

std::string joined(const std::vector<std::string>& cmd) {
  std::string s;
  for (const auto& a : cmd) {
    if (!s.empty()) s += ' ';
    s += shell_quote(a);
  }
  return s;
}

void write_script(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw InputError("--slurm", "cannot write " + file.string());
  out.close();
  fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
}

/// A number array of a summary: JSON writes a NaN (no value, e.g. no dominant frequency) as null.
std::vector<double> numbers(const json& a) {
  std::vector<double> v;
  for (const auto& x : a) v.push_back(x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>());
  return v;
}

}  // namespace

void write_scenario_array(const ScenarioArray& in) {
  const fs::path dir = fs::absolute(in.dir).lexically_normal();
  std::error_code ec;
  fs::create_directories(dir / "logs", ec);
  if (ec) throw InputError("--slurm", fmt::format("cannot create {}: {}", dir.string(), ec.message()));
  {
    std::ofstream names(dir / "scenarios.txt");
    for (const auto& n : in.scenarios) names << n << "\n";
    if (!names) throw InputError("--slurm", "cannot write " + (dir / "scenarios.txt").string());
  }
  const std::string d = shell_quote(dir.string()), wd = shell_quote(fs::absolute(in.workdir).string());
  const std::size_t n = in.scenarios.size();
  write_script(dir / "task.sh", fmt::format(R"(#!/usr/bin/env bash
# One scenario of the array: task.sh INDEX (0-based; under Slurm SLURM_ARRAY_TASK_ID), into runs/NAME/.
set -euo pipefail
dir={0}
i=${{1:-${{SLURM_ARRAY_TASK_ID:?give the scenario index, 0 to {1}}}}}
name=$(sed -n "$((i + 1))p" "$dir/scenarios.txt")
[ -n "$name" ] || {{ echo "task.sh: no scenario $i in $dir/scenarios.txt" >&2; exit 2; }}
export OMP_NUM_THREADS=${{SLURM_CPUS_PER_TASK:-${{OMP_NUM_THREADS:-{2}}}}}
cd {3}
rm -rf "$dir/runs/$name"
exec {4} --scenarios "$name" --out "$dir/runs/$name"
)",
                                            d, n - 1, in.cpus_per_task, wd, joined(in.task_command)));
  write_script(dir / "array.sbatch", fmt::format(R"(#!/usr/bin/env bash
# The scenarios as a Slurm job array (submit.sh gives --array): one task per scenario.
#SBATCH --job-name={0}
#SBATCH --cpus-per-task={1}
#SBATCH --output={2}/logs/%x-%A_%a.out
exec bash {3}/task.sh "$SLURM_ARRAY_TASK_ID"
)",
                                                 in.job_name, in.cpus_per_task, dir.string(), d));
  write_script(dir / "collect.sbatch", fmt::format(R"(#!/usr/bin/env bash
# The collect step: the tables and plots of every scenario from runs/*/summary.json (also runs as plain bash).
#SBATCH --job-name={0}-collect
#SBATCH --cpus-per-task=1
#SBATCH --output={1}/logs/%x-%j.out
set -euo pipefail
cd {2}
exec {3} --collect {4}
)",
                                                   in.job_name, dir.string(), wd, joined(in.collect_command), d));
  std::string submit = fmt::format(R"(#!/usr/bin/env bash
# Submits the array and its collect step to Slurm (sbatch), each waiting for what it needs.
set -euo pipefail
cd {0}
)",
                                   d);
  if (in.first_fills_cache && n > 1) {
    submit += "first=$(sbatch --parsable --array=0 array.sbatch)  # fills the shared cache\n";
    submit += fmt::format("rest=$(sbatch --parsable --array=1-{} --dependency=afterok:$first array.sbatch)\n", n - 1);
    submit += "sbatch --dependency=afterok:$rest collect.sbatch\n";
  } else {
    submit += fmt::format("all=$(sbatch --parsable --array=0-{} array.sbatch)\n", n - 1);
    submit += "sbatch --dependency=afterok:$all collect.sbatch\n";
  }
  write_script(dir / "submit.sh", submit);
  write_script(dir / "run_local.sh", fmt::format(R"(#!/usr/bin/env bash
# The same tasks and collect step on this machine, one after the other.
set -euo pipefail
for i in $(seq 0 {0}); do bash {1}/task.sh "$i"; done
bash {1}/collect.sbatch
)",
                                                 n - 1, d));
}

PipelineResult read_scenario_result(const fs::path& run_dir, const std::string& name) {
  const fs::path file = run_dir / "summary.json";
  std::ifstream in(file);
  if (!in) throw InputError("--collect", fmt::format("no {}: has the task of scenario {} run?", file.string(), name));
  json s;
  try {
    s = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError("--collect", fmt::format("{} is not a sensitivity summary: {}", file.string(), e.what()));
  }
  if (!s.contains("scenarios") || !s["scenarios"].contains(name))
    throw InputError("--collect", fmt::format("{} holds no scenario {}", file.string(), name));
  const json& e = s["scenarios"][name];
  PipelineResult r;
  r.distance_m = numbers(s.at("receivers_m"));
  const json& ppv = e.at("ppv_mm_s");
  r.ppv_x_mm_s = numbers(ppv.at("x")), r.ppv_y_mm_s = numbers(ppv.at("y"));
  r.ppv_z_mm_s = numbers(ppv.at("z")), r.ppv_vector_mm_s = numbers(ppv.at("vector"));
  r.dominant_frequency_hz = numbers(e.at("dominant_frequency_hz"));
  r.peak_dynamic_force_N = e.at("peak_dynamic_force_N"), r.peak_dynamic_wheel_force_N = e.at("peak_dynamic_wheel_force_N");
  r.warnings = e.at("warnings").get<std::vector<std::string>>();
  // The stages' time and memory: the task's per stage (its peak memory as a whole, on its last stage).
  for (const auto& [stage, sec] : e.at("seconds_per_stage").items()) r.stages.push_back({stage, 0, sec.get<double>(), 0, 0, false});
  if (!r.stages.empty()) {
    r.stages.back().peak_memory_mb = e.value("peak_memory_mb", 0.0);
    r.stages.back().cpu_seconds = e.value("cpu_seconds", 0.0);
  }
  if (e.contains("estimate") && e["estimate"].contains("seconds"))
    for (const auto& [stage, sec] : e["estimate"]["seconds"].items())
      if (stage != "total")
        r.estimates[stage] = {{"seconds", sec}, {"memory_mb", e["estimate"].value("memory_mb", json::object()).value(stage, 0.0)}};
  return r;
}

}  // namespace roadvib::pipeline
