// One Green's-function run of the spectral-element ground model: per load class (green/track_green.hpp) a
// band-limited unit impulse (green/pulse.hpp) on the track's line of surface nodes of that class next to the
// element edge at x = 0, the response recorded at the element edges from -x_max to x_max on each receiver's
// line y = -d. The model must have an element edge at x = 0 and equal elements along x from -x_max to x_max
// (sem::GroundModelSpec::x_lattice_origin_m = 0); its x range and faces are the caller's (the ground stage
// gives it the moving-load run's margins). With a twin track, a second line at twin_track_y_m takes the same
// impulse: the run gives a paired entry (green/track_green.hpp). With checkpoints, each class has its own,
// kept until the last class ends.
#pragma once

#include <limits>
#include <ostream>
#include <vector>

#include "roadvib/green/track_green.hpp"
#include "roadvib/sem/ground_model.hpp"
#include "roadvib/sem/ground_run.hpp"

namespace roadvib::green {

struct TrackGreenRun {
  double track_y_m = 0;
  double twin_track_y_m = std::numeric_limits<double>::quiet_NaN();  ///< NaN: one patch
  double patch_length_m = 0.20, patch_width_m = 0.25;  ///< the length is stored (the convolution spreads it)
  std::vector<double> receiver_distance_m;  ///< receiver lines at y = -d
  double x_max_m = 0;      ///< record from x = 0 to at least here (rounded up to the next element edge)
  double duration_s = 0;   ///< series length after zero lag
  PulseSpec pulse;         ///< design_pulse(...)
  double output_dt_s = 1e-3;  ///< sampling: block means of round(output_dt / dt) steps
  double fmax_hz = 0;      ///< the model's resolution target (stored)
  /// Steps (plan_ground_steps), damping, progress and label; its receivers, duration, ramp and t_begin are
  /// set by the run.
  sem::GroundRunCase run;
};

/// Runs the impulse and returns the functions (key_text and key_hash left to the caller).
TrackGreen run_track_green(const sem::GroundModel& model, const TrackGreenRun& spec, std::ostream& log);

}  // namespace roadvib::green
