// The whole-run case -> the command-line options of the three stage programs, and the checks that can be
// made before anything runs or is written (files named by the case exist, model parameter names).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "run_case.hpp"

namespace roadvib::pipeline {

/// Where one run of the three stages writes (folders inside an OutputDir's staging area).
struct StageDirs {
  std::filesystem::path vehicle, ground, post;
};

struct StageArgs {
  std::vector<std::string> vehicle, ground, post;
  std::filesystem::path forces_csv;  // the ground step's input (the vehicle stage's, or the case's re-run file)
  bool run_vehicle = true;
};

/// A path key of the case: relative paths in a case file are relative to that file's folder.
std::filesystem::path case_path(const RunCase& rc, const std::string& id);

/// Options of each stage (--key=value); keys not in the case are left to the stage's default.
StageArgs stage_args(const RunCase& rc, const StageDirs& dirs);

/// An InputError for key `id` carrying the file and line where the case set it.
[[noreturn]] void case_error(const RunCase& rc, const std::string& id, const std::string& message);

/// Checks before any stage runs: the contact-force file of a re-run and the obstacle profile exist, and
/// every [vehicle.parameters] name is a parameter of the model (truck_over_bump --list-params).
void check_case(const RunCase& rc, const std::filesystem::path& bin_dir);

}  // namespace roadvib::pipeline
