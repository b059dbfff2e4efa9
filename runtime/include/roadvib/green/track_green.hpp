// The Green's functions of one wheel track of a road that does not change along x: the response of the
// ground model, per newton, to a band-limited impulse (green/pulse.hpp) on one tyre patch centred at
// (x = 0, y = track_y_m), recorded on the surface at x = x_m[i] (the GLL nodes of the surface elements from
// x = 0 to x_max_m) and at each receiver's y. Because the road and the soil are invariant along x, the
// response at a receiver (x_r, y_r) to a load at (x_w, track) is G(x_r - x_w, y_r) for every x_w; the
// vertical load's response is even in x for the y and z components and odd for the x component, so only
// x >= 0 is stored. Along x the recorded field is interpolated with the elements' own Lagrange basis on
// their GLL nodes, which is the spectral-element field itself at any x.
// A paired entry holds the response to two patches loaded together by the same impulse (at track_y_m and
// twin_track_y_m): by linearity, the sum of the two tracks' functions, which serves exactly every pair of
// wheels that run on those tracks side by side with equal forces (the two wheels of a planar vehicle's axle).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace roadvib::green {

/// The impulse's band limit (green/pulse.hpp): flat within `ripple` up to f_pass_hz, below `ripple` above
/// f_stop_hz; half_length_s: the pulse lasts 2 half_length_s, centred on the series' zero lag.
struct PulseSpec {
  double f_pass_hz = 0, f_stop_hz = 0, ripple = 1e-3, half_length_s = 0;
};

/// Where an entry's patches lie: one track at y_m, or a pair with its twin at twin_y_m (NaN: one track).
struct TrackPlace {
  double y_m = 0;
  double twin_y_m = std::numeric_limits<double>::quiet_NaN();
  bool paired() const { return !std::isnan(twin_y_m); }
};

/// Components per recorded point, as receivers.csv orders them: 0-2 u x y z [m/N], 3-5 v [m/s/N], 6-8 a [m/s^2/N].
inline constexpr std::size_t kGreenComponents = 9;

struct TrackGreen {
  std::string key_text;      ///< canonical text of everything the functions depend on (green/green_key.hpp)
  std::string key_hash;      ///< 16 hex digits of the FNV-1a 64-bit hash of key_text: names the cache entry
  std::string version;       ///< roadvib version that computed them
  double track_y_m = 0;      ///< y of the loaded patch's centre (the vehicle's centre line is y = 0)
  /// y of the second patch of a paired entry (loaded with the first, same force); NaN: one track.
  double twin_track_y_m = std::numeric_limits<double>::quiet_NaN();
  double patch_length_m = 0, patch_width_m = 0;
  int order = 0;                          ///< spectral-element order (interpolation along x)
  std::vector<double> x_edges_m;          ///< element edges along x from 0 to x_max_m, ascending
  std::vector<double> x_m;                ///< recording grid: the elements' GLL nodes, (edges - 1) * order + 1 values
  std::vector<double> receiver_distance_m;  ///< receiver at y = -d
  std::vector<double> receiver_z_m;         ///< surface height at each receiver (road top on the road)
  double dt_s = 0;            ///< sampling of the series (block means of the run's steps)
  double step_dt_s = 0;       ///< the run's time step: a block's mean time is (dt_s - step_dt_s) / 2 after its start
  std::size_t lag0 = 0;       ///< sample index of zero lag (the pulse's centre): sample i is lag (i - lag0) dt_s
  std::size_t n_t = 0;        ///< samples per series
  PulseSpec pulse;
  double x_max_m = 0, duration_s = 0, fmax_hz = 0;
  /// Series, float: element ((r * x_m.size() + i) * kGreenComponents + c) * n_t + k is component c at
  /// receiver r, x = x_m[i], sample k.
  std::vector<float> data;

  bool paired() const { return !std::isnan(twin_track_y_m); }
  std::size_t n_x() const { return x_m.size(); }
  std::size_t n_receivers() const { return receiver_distance_m.size(); }
  const float* series(std::size_t r, std::size_t i, std::size_t c) const {
    return data.data() + ((r * n_x() + i) * kGreenComponents + c) * n_t;
  }
  float* series(std::size_t r, std::size_t i, std::size_t c) {
    return data.data() + ((r * n_x() + i) * kGreenComponents + c) * n_t;
  }
};

}  // namespace roadvib::green
