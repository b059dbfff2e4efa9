// The Green's-function route's estimate besides its impulse runs' stepping (see the header).
#include "green_estimate.hpp"

#include <cmath>

namespace roadvib::stages {

namespace {
/// The rate at which a cache file (HDF5, Fletcher-32 checksums) is assumed to be read or written, bytes/s.
constexpr double kCacheBytesPerSecond = 200e6;
/// The HDF5 library's own memory once a file is open, MB.
constexpr double kHdf5LibraryMb = 4;
}  // namespace

std::size_t green_run_steps(double dt_s, std::size_t k, double half_length_s, double duration_s) {
  const double dt_g = double(k) * dt_s;
  const auto lag0 = std::size_t(std::ceil(half_length_s / dt_g - 1e-9));
  return (lag0 + std::size_t(std::ceil(duration_s / dt_g - 1e-9)) + 1) * k;
}

Estimate green_estimate(const std::vector<double>& x_edges_m, int order, double dt_s, std::size_t k,
                        double half_length_s, double duration_s, const std::vector<green::TrackPlace>& tracks, std::size_t runs,
                        const sem::WheelForces& forces, const green::ConvolutionCase& cc, std::size_t n_receivers,
                        std::size_t n_samples) {
  Estimate e;
  // The stored series: per load class, receiver and recorded edge (-x_max..x_max), nine components.
  const std::size_t n_x = green::recorded_edges(x_edges_m.size() - 1), n_classes = green::load_classes(order);
  const double track_bytes = double(n_classes * n_x * n_receivers * green::kGreenComponents * n_samples) * sizeof(float);
  const std::size_t n_tracks = tracks.size();
  constexpr double MB = 1024.0 * 1024.0;
  e.add_memory("functions", double(n_tracks) * track_bytes / MB);
  // Reading or writing a cache file: the HDF5 library's own memory.
  e.add_memory("cache io", kHdf5LibraryMb);
  // The convolution's own arrays: the output columns, the loads' spectra (two per track and stored series).
  const double n_out = std::ceil(cc.duration_s / (double(k) * dt_s)), n_freq = 0.5 * (n_out + double(n_samples));
  e.add_memory("convolution", (double(n_receivers * green::kGreenComponents) * n_out * 8 +
                               2.0 * double(n_tracks * n_classes * n_x) * n_freq * 16) / MB);
  if (n_tracks > runs) e.add_time("cache read", double(n_tracks - runs) * track_bytes / kCacheBytesPerSecond);
  if (runs > 0) e.add_time("cache write", double(runs) * track_bytes / kCacheBytesPerSecond);
  e.add_time("convolution", green::convolution_seconds(x_edges_m, order, dt_s, k, half_length_s, duration_s, tracks,
                                                       forces, cc, n_receivers));
  return e;
}

}  // namespace roadvib::stages
