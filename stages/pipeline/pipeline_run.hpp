// One run of the three stages (vehicle -> ground -> post) of a whole-run case into a set of stage folders,
// each stage a library call in this process, with its results read back from the stages' files (PPV table
// of postprocess, peak dynamic forces, warnings, time and memory), shared by validation (one run) and
// sensitivity (one run per scenario).
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "roadvib/common/output_dir.hpp"
#include "run_case.hpp"
#include "stage_call.hpp"
#include "stage_cases.hpp"

namespace roadvib::pipeline {

struct PipelineResult {
  std::vector<StageRun> stages;
  std::shared_ptr<StageCases> cases;  // the stage cases as run (for the resolved case)
  // post/ppv.csv, one entry per receiver (free field, mm/s; dominant frequency of the largest component)
  std::vector<double> distance_m, ppv_x_mm_s, ppv_y_mm_s, ppv_z_mm_s, ppv_vector_mm_s, dominant_frequency_hz, kb_fmax;
  nlohmann::json peak_dynamic_force_N = nlohmann::json::array();        // per axle, N
  nlohmann::json peak_dynamic_wheel_force_N = nlohmann::json::array();  // per wheel, N
  std::vector<std::string> warnings;
  /// Each stage's estimate as it wrote it before its work (its summary's "estimate" object; null if none).
  nlohmann::json estimates = nlohmann::json::object();
  /// {"seconds": {stage: s, "total": sum}, "memory_mb": {stage: MB, "total": the largest}} of the estimates,
  /// for summary.json beside the measured seconds and peak_memory_mb.
  nlohmann::json estimate_figures() const;
  double seconds() const;
  double cpu_seconds() const;
  double peak_memory_mb() const;
};

/// Runs the stages with their logs appended to `log`. `label` prefixes the progress lines ("stage 2/3 ...",
/// each with its time and memory beside the stage's estimate) and the warnings printed after the stages; a
/// failing stage throws InputError naming it, after printing the end of its log.
PipelineResult run_pipeline(const RunCase& rc, const StageDirs& dirs, const std::filesystem::path& log,
                            const std::string& label);

/// On a ground stage split over MPI ranks (mpirun -np N validation ...), what the ranks above 0 do of rank
/// 0's run_pipeline: take its stage folders, wait for its vehicle stage, step their slabs of its ground
/// stage (rank 0 writes every file; run_pipeline announces the folders and waits with them).
void run_pipeline_ground_share(const RunCase& rc);

/// The output directory output.dir (staged: nothing is half-written). An unwritable one is an InputError
/// naming output.dir with the case file's line (or --out).
std::unique_ptr<OutputDir> open_output(const RunCase& rc);

/// DIN 4150-3 Table 1 guideline values (short-term, at building FOUNDATIONS) at each receiver's dominant
/// frequency, per building class, beside which the free-field PPV is reported (null below 1 Hz).
nlohmann::json din4150_guidelines(const std::vector<double>& dominant_frequency_hz);

/// The stage folders of one run in `dir`'s staging area, under `sub` ("" or "SCENARIO/"): absolute paths, so
/// that the stages' resolved cases name their files from any working directory.
StageDirs stage_dirs(OutputDir& dir, const std::string& sub = {});

/// The stages' resolved cases name the files as they were during the run (in the staging folder): after
/// OutputDir::commit, point them at their final places so that each stage can be re-run alone.
/// `folder`: the final folder holding vehicle/, ground/, post/; every `staging` prefix becomes `final_dir`.
void fix_staged_paths(const std::filesystem::path& folder, const std::string& staging, const std::string& final_dir);
/// The same for the stage folders under `sub` of `dir` after its commit (absolute staging and final folders).
void fix_staged_paths(const OutputDir& dir, const std::string& sub = {});

}  // namespace roadvib::pipeline
