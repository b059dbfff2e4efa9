// The ground stage's Green's-function route (method = green): for a road and soil that do not change along
// x, one impulse run per wheel track and load class (green/track_green_run.hpp) gives the response to a
// load anywhere on that track, so that any vehicle, obstacle and speed on the same ground is a convolution
// (green/convolution.hpp). The functions are cached (green/green_cache.hpp) by a hash of the ground, the
// box, the resolution, the receivers and the track; a run computes only the tracks the cache lacks. Wheels that
// run in pairs on two tracks with equal x and force histories (a planar vehicle: the vehicle step gives an
// axle's two wheels the same force; a per-axle file halves it onto them) share one impulse run with both
// patches loaded (a paired entry, exact by linearity), unless the cache already holds the tracks one by one.
//
// The impulse run's box: the moving-load run's y range, depth, faces, absorbing layer and lattice along x
// (equal elements, an edge at the load as the moving-load run has one at the receiver line); along x
// symmetric about the load (x = 0), to x_max + the margin on either side. Its pulse is flat to f_max within 0.1 % and stops at
// 1.5 f_max (green/pulse.hpp): the result is the moving-load run's with the forces low-passed so.
#pragma once

#include <filesystem>

#include "ground_setup.hpp"

namespace roadvib::stages {

/// The pulse's stop band over f_max.
inline constexpr double kGreenStopOverFmax = 1.5;
/// The automatic length after the travel time of the slowest surface wave to the farthest point, s.
inline constexpr double kGreenSettle_s = 1.0;

/// Writes receivers.csv, resolution.txt (of the impulse runs' model), case.toml and run.json into c.out,
/// as run_ground_stage does, from the Green's functions of every wheel track of the force file. The impulse
/// runs checkpoint into `checkpoints` (empty: none; ground_checkpoint.hpp); a track's checkpoint is removed
/// once its functions are in the cache.
void run_green_route(const GroundCase& c, const GroundSetup& s, const std::filesystem::path& checkpoints);

}  // namespace roadvib::stages
