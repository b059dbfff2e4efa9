// The whole-run case -> the typed cases of the three stages (through each stage's schema, key by key, with
// the case file's line as each value's origin), and the checks that can be made before anything runs or is
// written (files named by the case exist, model parameter names, the ground route).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "ground_stage.hpp"
#include "post_stage.hpp"
#include "roadvib/common/schema.hpp"
#include "run_case.hpp"
#include "vehicle_stage.hpp"

namespace roadvib::pipeline {

/// Where one run of the three stages writes (folders inside an OutputDir's staging area).
struct StageDirs {
  std::filesystem::path vehicle, ground, post;
};

/// The three stage cases of one run with their schemas (bound to them: not copyable or movable).
struct StageCases {
  StageCases();
  StageCases(const StageCases&) = delete;
  StageCases& operator=(const StageCases&) = delete;
  stages::VehicleStageCase vehicle;
  stages::GroundCase ground;
  stages::PostCase post;
  Schema vehicle_schema{"truck_over_bump", "vehicle"}, ground_schema{"ground_response", "ground"},
      post_schema{"postprocess", "post"};
  vehicle::ItemOrigin origin;        // model parameter -> "FILE:LINE"
  std::filesystem::path forces_csv;  // the ground step's input (the vehicle stage's, or the case's re-run file)
  bool run_vehicle = true;
  /// route = "hemisphere" without [ground] mesh: the hexahedral hemisphere is built into ground.mesh first, of
  /// this radius (build_hemisphere_mesh).
  bool build_mesh = false;
  double hemisphere_radius_m = 0;  ///< 0: twice the farthest receiver (mesh_ground's default)
  Schema& schema(Stage s);
  const Schema& schema(Stage s) const { return const_cast<StageCases*>(this)->schema(s); }
};

/// A path key of the case: relative paths in a case file are relative to that file's folder (on the command
/// line, to the working directory); absolute.
std::filesystem::path case_path(const RunCase& rc, const std::string& id);
/// The same, relative to the working directory when the key is (messages name it as the user would).
std::filesystem::path case_relative_path(const RunCase& rc, const std::string& id);

/// The stage cases of `rc` writing into `dirs`; keys the case leaves unset keep the stage's default.
std::unique_ptr<StageCases> stage_cases(const RunCase& rc, const StageDirs& dirs);

/// The hexahedral hemisphere of the ground case (its soil interfaces and road; elements of the box's size at its
/// f_max, order and points per wavelength) of radius R (0: twice the farthest receiver), written to DIR/hex_mesh.json (mesh_ground --elements
/// hexahedral writes the same). InputError("ground.hemisphere_radius_m") for a radius the road's core does not fit.
void build_hemisphere_mesh(const stages::GroundCase& g, double radius_m, const std::filesystem::path& dir);
/// The same checks without building (check_case calls it before any stage runs).
void check_hemisphere_mesh(const stages::GroundCase& g, double radius_m);

/// An InputError for key `id` carrying the file and line where the case set it.
[[noreturn]] void case_error(const RunCase& rc, const std::string& id, const std::string& message);

/// Checks before any stage runs: the contact-force file of a re-run and the obstacle profile exist, every
/// [vehicle.parameters] name is a parameter of the model, the ground route is one that runs, and every stage's
/// own checks of its case (stages::check_vehicle_case, check_ground_case, check_post_case: the layers'
/// physics, the receivers, the resolution, the filters, ...), each error naming the key where the case file
/// or the command line set it.
void check_case(const RunCase& rc);

/// `e`, thrown by stage `st` of the run of `rc` (naming a stage option, "--fmax-hz", "--soil layer 2"), named
/// as the user gave the key: FILE:LINE and its whole-run place ("ground.fmax_hz", "soil.layers 2"), or the
/// command-line option that set it.
InputError located(const RunCase& rc, const StageCases& c, Stage st, const InputError& e);

}  // namespace roadvib::pipeline
