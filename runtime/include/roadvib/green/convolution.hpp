// Receiver histories of moving wheel loads from stored Green's functions (green/track_green.hpp): for a
// road and soil invariant along x, u(x_r, y_r, t) = sum over wheels of the integral of
// G(x_r - x_w(tau), y_r; track of w; t - tau) F_w(tau) d tau (the moving-load model of Lombaert and Degrande,
// in the time domain). The integral is a sum over the stored sampling dt_G. Along x each wheel's tyre patch
// becomes its consistent nodal loads on the moving-load run's lattice (receiver line on an element edge,
// sem::axis_load_weights), and each node's response is the stored series of its load class at its offset
// from the receiver (a class above N/2: the mirror image, x components' sign changed). Per track and stored
// series the loads become one sequence a(tau) = sum_w F_w w_node(x_w) dt_G (and its signed twin for the x
// components), so that u = sum a * G: one FFT convolution per series, summed in the frequency domain (FFTW).
// The result is the moving-load run of the same model, receivers on the lattice's edges, with its forces
// filtered by the pulse's spectrum (green/pulse.hpp), sampled as receivers.csv is (block means of the run's
// steps). The pulse is centred on zero lag, so the forces are read up to its half-length past the window's
// end (from the file, or its last values held): the end of the window is not an end of the load. A paired
// entry's sequences are those of the wheels on its first track, once: they must equal those on its twin (to
// 1e-12), else an InputError("--forces").
#pragma once

#include <string>
#include <vector>

#include "roadvib/common/csv.hpp"
#include "roadvib/green/track_green.hpp"
#include "roadvib/sem/contact_forces.hpp"
#include "roadvib/sem/moving_load.hpp"

namespace roadvib::green {

struct ConvolutionCase {
  double t_begin_s = 0;    ///< start, in the force file's time
  double duration_s = 0;
  double ramp_s = 0.5;     ///< raised-cosine switch-on of the forces, as the moving-load run's
  double x_shift_m = 0;    ///< road x = force-file x + x_shift_m
  double receiver_x_m = 0; ///< x of the receiver line
  sem::LoadPart load = sem::LoadPart::total;
  double y_path_m = 0;     ///< the vehicle's centre line in the road's frame
  std::vector<std::string> receiver_names;  ///< one per stored receiver, in their order (receivers.csv columns)
  double track_tolerance_m = 1e-3;          ///< a wheel runs on a stored track when its y is this close
  bool progress = true;                     ///< the progress line
};

/// Index of the stored track (in `track_y_m`) of each wheel. InputError naming the wheel's y column (per
/// wheel files; "track width" for per-axle ones) with the tracks available, when a wheel runs on no stored
/// track or changes its y during [t_begin, t_end].
std::vector<std::size_t> assign_tracks(const sem::WheelForces& forces, const std::vector<double>& track_y_m,
                                       const ConvolutionCase& c);

/// receivers.csv's table (t_s in the force file's time, then NAME_ux_m ... NAME_az_m_s2 per receiver) from
/// the tracks' functions (all with the same receivers and sampling; a paired entry serves the wheels of both
/// its tracks). InputError("--forces ...") when the
/// file does not cover the run or a wheel comes farther than the stored x_max from the receiver line.
Table convolve(const std::vector<const TrackGreen*>& tracks, const sem::WheelForces& forces, const ConvolutionCase& c);

/// What convolve(tracks, forces, c) will take, s, for the entries `tracks` of `n_receivers` receivers on the lattice
/// `x_edges_m` (its edges from 0 to x_max) of order `order`, sampled every k = `steps_per_sample` steps of
/// `step_dt_s` over `duration_s` after the pulse's centre (its half-length `half_length_s` before it), as
/// run_track_green records them: convolve itself, timed on stand-ins of the tracks (zero series of that
/// grid and sampling) with two receivers, scaled to n_receivers.
double convolution_seconds(const std::vector<double>& x_edges_m, int order, double step_dt_s, std::size_t steps_per_sample,
                           double half_length_s, double duration_s, const std::vector<TrackPlace>& tracks,
                           const sem::WheelForces& forces, const ConvolutionCase& c, std::size_t n_receivers);

/// The fraction of the loaded forces' dynamic energy (their deviation from the static part, as ramped in
/// the run) above f_hz, over [t_begin, t_begin + duration]: how much of the force lies outside a band.
double force_energy_above(const sem::WheelForces& forces, const ConvolutionCase& c, double f_hz);

}  // namespace roadvib::green
