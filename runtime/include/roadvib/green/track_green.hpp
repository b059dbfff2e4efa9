// The Green's functions of one wheel track of a road that does not change along x, on a lattice of equal
// elements along x (sem::GroundModelSpec::x_lattice_origin_m): the response of the ground model, per newton,
// to a band-limited impulse (green/pulse.hpp) on the track's line of surface nodes at one x, recorded on the
// surface at the lattice's element edges x = x_m[i] (-x_max..x_max) and at each receiver's y.
// A discrete model on a lattice is invariant under shifts by whole elements, not by any distance: the
// response to a load on a GLL node depends on where in its element the node sits (its class a = 0..N-1 for
// elements of order N). One impulse run per class therefore gives the response at an element edge to a load
// on any node, exactly, and a tyre patch anywhere is the sum of its consistent nodal loads (the moving-load
// run's own): convolve() reproduces the moving-load run of the same model, receivers on element edges.
// Mirror symmetry halves the runs: the lattice mirrored about x = 0 puts class N - a where a was, so the
// load classes stored are a = 0..N/2 (load_x_m: their nodes in the element [0, h]), and class N - a's response
// is class a's at -x with the x components' sign changed. The load's lateral shape is the tyre patch's
// (its width's consistent nodal loads about track_y_m).
// A paired entry holds the response to two tracks loaded together by the same impulse (at track_y_m and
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

/// Load classes stored for elements of order N: a = 0..N/2 (the others are their mirror images).
inline std::size_t load_classes(int order) { return std::size_t(order) / 2 + 1; }

/// Recording points of functions reaching n_elements lattice elements from the load: the edges -x_max..x_max.
inline std::size_t recorded_edges(std::size_t n_elements) { return 2 * n_elements + 1; }

struct TrackGreen {
  std::string key_text;      ///< canonical text of everything the functions depend on (green/green_key.hpp)
  std::string key_hash;      ///< 16 hex digits of the FNV-1a 64-bit hash of key_text: names the cache entry
  std::string version;       ///< roadvib version that computed them
  double track_y_m = 0;      ///< y of the loaded patch's centre (the vehicle's centre line is y = 0)
  /// y of the second patch of a paired entry (loaded with it, same force); NaN: one track.
  double twin_track_y_m = std::numeric_limits<double>::quiet_NaN();
  double patch_length_m = 0, patch_width_m = 0;
  int order = 0;                          ///< spectral-element order N
  std::vector<double> x_edges_m;          ///< the lattice's element edges from 0 to x_max_m (equal elements)
  std::vector<double> load_x_m;           ///< per load class a = 0..N/2: the loaded node's x in the element [0, h]
  std::vector<double> x_m;                ///< recording points: the edges from -x_max_m to x_max_m, 2 (edges - 1) + 1 values
  std::vector<double> receiver_distance_m;  ///< receiver at y = -d
  std::vector<double> receiver_z_m;         ///< surface height at each receiver (road top on the road)
  double dt_s = 0;            ///< sampling of the series (block means of the run's steps)
  double step_dt_s = 0;       ///< the run's time step: a block's mean time is (dt_s - step_dt_s) / 2 after its start
  std::size_t lag0 = 0;       ///< sample index of zero lag (the pulse's centre): sample i is lag (i - lag0) dt_s
  std::size_t n_t = 0;        ///< samples per series
  PulseSpec pulse;
  double x_max_m = 0, duration_s = 0, fmax_hz = 0;
  /// Series, float: element (((a * n_receivers + r) * x_m.size() + i) * kGreenComponents + c) * n_t + k is
  /// component c at receiver r, x = x_m[i], sample k, of the load on class a.
  std::vector<float> data;

  bool paired() const { return !std::isnan(twin_track_y_m); }
  double element_m() const { return x_edges_m[1] - x_edges_m[0]; }
  std::size_t n_classes() const { return load_x_m.size(); }
  std::size_t n_x() const { return x_m.size(); }
  std::size_t n_receivers() const { return receiver_distance_m.size(); }
  std::size_t offset(std::size_t a, std::size_t r, std::size_t i, std::size_t c) const {
    return (((a * n_receivers() + r) * n_x() + i) * kGreenComponents + c) * n_t;
  }
  const float* series(std::size_t a, std::size_t r, std::size_t i, std::size_t c) const { return data.data() + offset(a, r, i, c); }
  float* series(std::size_t a, std::size_t r, std::size_t i, std::size_t c) { return data.data() + offset(a, r, i, c); }
};

/// Sets g's lattice along x: n_elements elements of h from the load (x_edges_m, x_max_m), the recorded edges
/// (x_m) and the load classes' nodes (load_x_m) from the GLL points gll_x on [-1, 1] of g.order.
inline void set_lattice(TrackGreen& g, double h, std::size_t n_elements, const std::vector<double>& gll_x) {
  g.x_edges_m.clear(), g.x_m.clear(), g.load_x_m.clear();
  for (std::size_t e = 0; e <= n_elements; ++e) g.x_edges_m.push_back(double(e) * h);
  for (std::size_t i = 0; i < recorded_edges(n_elements); ++i) g.x_m.push_back((double(i) - double(n_elements)) * h);
  for (std::size_t a = 0; a < load_classes(g.order); ++a) g.load_x_m.push_back(0.5 * (gll_x[a] + 1) * h);
  g.x_max_m = g.x_edges_m.back();
}

}  // namespace roadvib::green
