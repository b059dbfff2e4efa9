// Checkpoints of the ground stage: where they live (a folder beside the output folder, OUT.checkpoint, or
// --checkpoint-dir; --resume DIR reads and continues them), the identity of each run (the moving-load run:
// its resolved case and the force file's content; an impulse run: its Green's functions' key and length)
// and their removal once the run's results are safe. Each run is one file named by its key's hash, so one
// folder serves every run of a job (sensitivity's scenarios, the wheel tracks).
#pragma once

#include <filesystem>
#include <string>

#include "ground_stage.hpp"
#include "roadvib/sem/run_checkpoint.hpp"

namespace roadvib::stages {

/// The checkpoint folder of a run of `c` (empty: no checkpoints). Checks --checkpoint-every-s and --resume
/// (InputErrors naming them: a negative or non-finite interval, a missing folder, a folder without any
/// checkpoint).
std::filesystem::path checkpoint_folder(const GroundCase& c);

/// The moving-load run's checkpoint in `folder` (empty folder: disabled). With --resume and
/// c.resume_strict, a folder holding moving-load checkpoints of other runs but none of this one is an
/// InputError naming the first difference (or the damage of one that cannot be read).
sem::CheckpointPolicy direct_checkpoint(const GroundCase& c, const std::filesystem::path& folder);

/// The impulse run's checkpoint of one wheel track: `key` is the track's Green's functions' key, `length`
/// the run's reach and duration as text (runs of one key may differ in them).
sem::CheckpointPolicy track_checkpoint(const GroundCase& c, const std::filesystem::path& folder, const std::string& key,
                                       const std::string& length);

/// Removes a finished run's checkpoint, and the folder once it is empty.
void finish_checkpoint(const sem::CheckpointPolicy& policy);

}  // namespace roadvib::stages
