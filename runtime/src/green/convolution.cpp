// Convolution of moving wheel loads with stored Green's functions (see the header).
#include "roadvib/green/convolution.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fftw3.h>
#include <fmt/format.h>
#include <memory>
#include <numbers>

#include "roadvib/common/error.hpp"
#include "roadvib/common/estimate.hpp"
#include "roadvib/common/progress.hpp"
#include "roadvib/sem/gll.hpp"

namespace roadvib::green {

namespace {

/// The force file's value of series `v` at t (linear interpolation, as the moving-load run reads it).
double at(const std::vector<double>& t, const std::vector<double>& v, double tq) {
  auto k = std::size_t(std::upper_bound(t.begin(), t.end(), tq) - t.begin());
  k = std::clamp<std::size_t>(k, 1, t.size() - 1) - 1;
  const double s = std::clamp((tq - t[k]) / (t[k + 1] - t[k]), 0.0, 1.0);
  return (1 - s) * v[k] + s * v[k + 1];
}

std::string y_column(const sem::WheelForces& f, std::size_t j) {
  return f.per_wheel ? fmt::format("--forces y_wheel{}_m", j + 1) : std::string("track width");
}

std::string wheel_text(const sem::WheelForces& f, std::size_t j) {
  if (f.per_wheel) return fmt::format("wheel {}", j + 1);
  return fmt::format("axle {}'s wheel at -+track/2 (track {:g} m)", f.wheels[j].axle, f.track_width_m);
}

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
template <class T>
using FftwBuffer = std::unique_ptr<T[], FftwFree>;
template <class T>
FftwBuffer<T> fftw_buffer(std::size_t n) {
  return FftwBuffer<T>(static_cast<T*>(fftw_malloc(sizeof(T) * n)));
}

/// A size >= n with factors 2, 3 and 5 only (fast for FFTW).
std::size_t fft_size(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(n, 2);; ++m) {
    std::size_t r = m;
    for (std::size_t p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

/// The raised-cosine switch-on weight at run time tr.
double ramp_weight(const ConvolutionCase& c, double tr) {
  return c.ramp_s > 0 && tr < c.ramp_s ? 0.5 * (1 - std::cos(std::numbers::pi * tr / c.ramp_s)) : 1.0;
}

/// The loaded force of wheel j at time t of the file (its chosen part, ramped from t_begin).
double loaded_force(const sem::WheelForces& f, std::size_t j, const ConvolutionCase& c, double t) {
  const auto& w = f.wheels[j];
  return ramp_weight(c, t - c.t_begin_s) * at(f.t_s, c.load == sem::LoadPart::total ? w.F_N : w.F_dynamic_N, t);
}

void check_cover(const sem::WheelForces& f, const ConvolutionCase& c) {
  const double tol = 1e-9 * (f.t_s.back() - f.t_s.front());
  if (c.t_begin_s < f.t_s.front() - tol || c.t_begin_s + c.duration_s > f.t_s.back() + tol)
    throw InputError("--forces", fmt::format("{} covers t = {:g}..{:g} s, the run needs t = {:g}..{:g} s", f.source,
                                             f.t_s.front(), f.t_s.back(), c.t_begin_s, c.t_begin_s + c.duration_s));
}

}  // namespace

std::vector<std::size_t> assign_tracks(const sem::WheelForces& f, const std::vector<double>& track_y,
                                       const ConvolutionCase& c) {
  std::string available;
  for (double y : track_y) {
    if (!available.empty()) available += ", ";
    available += fmt::format("{:g}", y);
  }
  if (available.empty()) available = "none";
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < f.n_wheels(); ++j) {
    const auto& y = f.wheels[j].y_m;
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < f.t_s.size(); ++i)
      if (f.t_s[i] >= c.t_begin_s - 1e-9 && f.t_s[i] <= c.t_begin_s + c.duration_s + 1e-9)
        lo = std::min(lo, y[i]), hi = std::max(hi, y[i]);
    if (lo > hi) lo = hi = at(f.t_s, y, c.t_begin_s);
    if (hi - lo > c.track_tolerance_m)
      throw InputError(y_column(f, j), fmt::format("{} moves laterally from y = {:g} to {:g} m during the run: the "
                                                   "Green's functions hold wheels on straight tracks only (run the "
                                                   "moving-load route, --direct)",
                                                   wheel_text(f, j), lo, hi));
    const double yw = c.y_path_m + 0.5 * (lo + hi);
    std::size_t best = track_y.size();
    for (std::size_t k = 0; k < track_y.size(); ++k)
      if (std::abs(track_y[k] - yw) <= c.track_tolerance_m && (best == track_y.size() || std::abs(track_y[k] - yw) < std::abs(track_y[best] - yw)))
        best = k;
    if (best == track_y.size())
      throw InputError(y_column(f, j), fmt::format("{} runs at y = {:g} m, where no Green's functions are stored "
                                                   "(tracks available for this ground: y = {} m)",
                                                   wheel_text(f, j), yw, available));
    out.push_back(best);
  }
  return out;
}

Table convolve(const std::vector<const TrackGreen*>& tracks, const sem::WheelForces& f, const ConvolutionCase& c) {
  require(!tracks.empty(), "convolve", "no Green's functions");
  require(c.duration_s > 0, "--duration-s", "must be positive");
  check_cover(f, c);
  const TrackGreen& g0 = *tracks.front();
  for (const auto* g : tracks)
    if (g->dt_s != g0.dt_s || g->step_dt_s != g0.step_dt_s || g->receiver_distance_m != g0.receiver_distance_m ||
        g->order != g0.order)
      throw std::invalid_argument("convolve: the tracks differ in sampling, order or receivers");
  require(c.receiver_names.size() == g0.n_receivers(), "convolve", "one receiver name per stored receiver");
  // The stored tracks, a paired entry's twin included: each wheel's entry and its side of a pair (0, 1).
  std::vector<double> track_y;
  std::vector<std::size_t> entry_of, side_in_entry;
  for (std::size_t tr = 0; tr < tracks.size(); ++tr) {
    track_y.push_back(tracks[tr]->track_y_m), entry_of.push_back(tr), side_in_entry.push_back(0);
    if (tracks[tr]->paired()) track_y.push_back(tracks[tr]->twin_track_y_m), entry_of.push_back(tr), side_in_entry.push_back(1);
  }
  const auto stored_track = assign_tracks(f, track_y, c);
  std::vector<std::size_t> track_of, side_of;
  for (std::size_t j = 0; j < f.n_wheels(); ++j)
    track_of.push_back(entry_of[stored_track[j]]), side_of.push_back(side_in_entry[stored_track[j]]);

  // Output samples as the moving-load run's receivers.csv: block means of k steps at the block's mean time.
  const double dt = g0.step_dt_s, dtg = g0.dt_s;
  const auto k = std::max<std::size_t>(1, std::size_t(std::lround(dtg / dt)));
  const auto n_steps = std::size_t(std::ceil(c.duration_s / dt - 1e-9)) + 1;
  const std::size_t n_out = n_steps / k;
  require(n_out >= 1, "--duration-s", "shorter than one output sample");
  std::size_t n_t_max = 0, lag_max = 0;
  for (const auto* g : tracks) n_t_max = std::max(n_t_max, g->n_t), lag_max = std::max(lag_max, g->lag0);
  // The pulse is centred on zero lag: output n reads the (filtered) forces up to lag0 samples after it, so the
  // forces go on past the window by that much (from the file, or its last values held), as if the run went
  // on; no abrupt end of the load is filtered into the last lag0 samples.
  const std::size_t n_in = n_out + lag_max;
  const std::size_t L = fft_size(n_in + n_t_max);
  const std::size_t nf = L / 2 + 1;
  const std::size_t nr = g0.n_receivers();
  const sem::Gll gll = sem::make_gll(g0.order);
  const auto N = std::size_t(g0.order);

  // Per track and stored series (load class a, recording point i): the load sequences (even: y, z
  // components; odd: x), as spectra.
  struct NodeLoad {
    std::size_t cls, point;
    std::vector<std::complex<double>> even, odd;
  };
  std::vector<std::vector<NodeLoad>> loads(tracks.size());
  auto in = fftw_buffer<double>(L);
  auto spec = fftw_buffer<fftw_complex>(nf);
  fftw_plan fwd = fftw_plan_dft_r2c_1d(int(L), in.get(), spec.get(), FFTW_ESTIMATE);
  fftw_plan inv = fftw_plan_dft_c2r_1d(int(L), spec.get(), in.get(), FFTW_ESTIMATE);
  for (std::size_t tr = 0; tr < tracks.size(); ++tr) {
    const TrackGreen& g = *tracks[tr];
    const std::size_t E = g.x_edges_m.size() - 1, nx = g.n_x(), nc = g.n_classes();
    const double hl = 0.5 * g.patch_length_m;
    const auto NE = long(N * E);
    // The moving-load run's lattice about the receiver line (an element edge), from -x_max to x_max: the
    // recorded edges, offsets from the receiver.
    const std::vector<double>& lattice = g.x_m;
    // Per side of a pair (one side for a single track): the load sequences of the wheels on it, per stored
    // series (class a, point i).
    std::vector<std::vector<double>> sides_even[2] = {std::vector<std::vector<double>>(nc * nx), std::vector<std::vector<double>>(nc * nx)};
    std::vector<std::vector<double>> sides_odd[2] = {std::vector<std::vector<double>>(nc * nx), std::vector<std::vector<double>>(nc * nx)};
    for (std::size_t j = 0; j < f.n_wheels(); ++j) {
      if (track_of[j] != tr) continue;
      auto& even = sides_even[side_of[j]];
      auto& odd = sides_odd[side_of[j]];
      for (std::size_t m = 0; m < n_in; ++m) {
        const double t = c.t_begin_s + double(m) * dtg;
        const double F = loaded_force(f, j, c, t) * dtg;
        const double xw = at(f.t_s, f.wheels[j].x_m, t) + c.x_shift_m;
        const double s_rel = xw - c.receiver_x_m, reach = std::abs(s_rel) + hl;
        if (reach > g.x_max_m + 1e-9 && m >= n_out) continue;  // past the window: beyond the functions' reach
        if (reach > g.x_max_m + 1e-9)
          throw InputError(f.per_wheel ? fmt::format("--forces x_wheel{}_m", j + 1) : fmt::format("--forces x_axle{}_m", f.wheels[j].axle),
                           fmt::format("{}'s patch reaches {:g} m from the receiver line at t = {:g} s; the Green's "
                                       "functions reach {:g} m (a larger --green-x-max-m, or a shorter run)",
                                       wheel_text(f, j), reach, t, g.x_max_m));
        // The patch's consistent nodal loads on the lattice (as the moving-load run places them); node q at
        // x = e h + x_a (a = 0..N-1) is class a, or the mirror image of class N - a (green/track_green.hpp).
        for (const auto& [q, w] : sem::axis_load_weights(lattice, gll, s_rel - hl, s_rel + hl)) {
          const long qr = long(q) - NE;
          const long e = qr >= 0 ? qr / long(N) : -((-qr + long(N) - 1) / long(N));
          const auto a = std::size_t(qr - e * long(N));
          const bool mirrored = a > N / 2;
          const std::size_t cls = mirrored ? N - a : a;
          const long jx = mirrored ? e + 1 : -e;  // the recording edge: offset jx h - x_cls = receiver - node
          const auto slot = cls * nx + std::size_t(jx + long(E));
          if (even[slot].empty()) even[slot].assign(n_in, 0.0), odd[slot].assign(n_in, 0.0);
          even[slot][m] += F * w;
          odd[slot][m] += (mirrored ? -1.0 : 1.0) * F * w;
        }
      }
    }
    // A paired entry is the response to both patches under one force: it holds when the wheels on one side
    // load the grid exactly as those on the other (the two wheels of each axle of a planar vehicle).
    const auto& even = sides_even[0];
    const auto& odd = sides_odd[0];
    if (g.paired())
      for (std::size_t slot = 0; slot < nc * nx; ++slot) {
        const auto &a = sides_even[0][slot], &b = sides_even[1][slot];
        double scale = 0, worst = 0;
        for (std::size_t m = 0; m < std::max(a.size(), b.size()); ++m) {
          const double va = m < a.size() ? a[m] : 0, vb = m < b.size() ? b[m] : 0;
          scale = std::max(scale, std::abs(va)), worst = std::max(worst, std::abs(va - vb));
        }
        if (worst > 1e-12 * scale)
          throw InputError("--forces", fmt::format("{}: the wheels on the track y = {:g} m do not carry the forces of "
                                                   "those on y = {:g} m, which the paired Green's functions of the "
                                                   "two tracks need (store the tracks one by one)",
                                                   f.source, g.track_y_m, g.twin_track_y_m));
      }
    // Sample i of a stored series is lag (i - lag0) dt_G: output n reads the linear convolution at n + lag0,
    // a circular shift folded into the loads' spectra as exp(+2 pi i q lag0 / L).
    auto transform = [&](const std::vector<double>& a) {
      std::fill(in.get(), in.get() + L, 0.0);
      std::copy(a.begin(), a.end(), in.get());
      fftw_execute(fwd);
      std::vector<std::complex<double>> s(nf);
      for (std::size_t q = 0; q < nf; ++q)
        s[q] = std::complex<double>(spec[q][0], spec[q][1]) *
               std::polar(1.0, 2 * std::numbers::pi * double((q * g.lag0) % L) / double(L));
      return s;
    };
    for (std::size_t slot = 0; slot < nc * nx; ++slot)
      if (!even[slot].empty()) loads[tr].push_back({slot / nx, slot % nx, transform(even[slot]), transform(odd[slot])});
  }

  // Per receiver and component: U = sum over tracks and nodes of A_k G_k, then one inverse transform.
  Table table;
  std::vector<double> time(n_out);
  for (std::size_t n = 0; n < n_out; ++n) time[n] = c.t_begin_s + double(n) * dtg + 0.5 * (dtg - dt);
  table.add_column("t_s", time);
  static const char* suffix[kGreenComponents] = {"ux_m", "uy_m", "uz_m", "vx_m_s", "vy_m_s", "vz_m_s", "ax_m_s2", "ay_m_s2", "az_m_s2"};
  std::vector<std::vector<double>> columns(nr * kGreenComponents);
  Progress progress("green: convolution", c.progress);
  std::vector<std::complex<double>> U(nf);
  for (std::size_t r = 0; r < nr; ++r) {
    for (std::size_t comp = 0; comp < kGreenComponents; ++comp) {
      std::fill(U.begin(), U.end(), 0.0);
      const bool odd = comp % 3 == 0;  // the x components: odd in x
      for (std::size_t tr = 0; tr < tracks.size(); ++tr) {
        const TrackGreen& g = *tracks[tr];
        for (const auto& nl : loads[tr]) {
          std::fill(in.get(), in.get() + L, 0.0);
          const float* s = g.series(nl.cls, r, nl.point, comp);
          for (std::size_t i = 0; i < g.n_t; ++i) in[i] = s[i];
          fftw_execute(fwd);
          const auto& A = odd ? nl.odd : nl.even;
          for (std::size_t q = 0; q < nf; ++q) U[q] += A[q] * std::complex<double>(spec[q][0], spec[q][1]);
        }
      }
      for (std::size_t q = 0; q < nf; ++q) spec[q][0] = U[q].real(), spec[q][1] = U[q].imag();
      fftw_execute(inv);
      auto& col = columns[r * kGreenComponents + comp];
      col.resize(n_out);
      for (std::size_t n = 0; n < n_out; ++n) col[n] = in[n] / double(L);
    }
    progress.update(double(r + 1) / double(nr));
  }
  progress.finish();
  fftw_destroy_plan(fwd);
  fftw_destroy_plan(inv);
  for (std::size_t r = 0; r < nr; ++r)
    for (std::size_t comp = 0; comp < kGreenComponents; ++comp)
      table.add_column(c.receiver_names[r] + "_" + suffix[comp], columns[r * kGreenComponents + comp]);
  return table;
}

double convolution_seconds(const std::vector<double>& x_edges_m, int order, double step_dt_s, std::size_t steps_per_sample,
                           double half_length_s, double duration_s, const std::vector<TrackPlace>& places,
                           const sem::WheelForces& forces, const ConvolutionCase& c, std::size_t n_receivers) {
  if (n_receivers == 0 || places.empty()) return 0;
  // Stand-ins of the tracks: run_track_green's grid and sampling, zero series.
  TrackGreen g;
  g.order = order;
  const double h = x_edges_m[1] - x_edges_m[0];
  set_lattice(g, h, x_edges_m.size() - 1, sem::make_gll(order).x);
  g.patch_length_m = 0.1 * h;  // a stand-in: the work hardly depends on the patch's length
  g.step_dt_s = step_dt_s, g.dt_s = double(steps_per_sample) * step_dt_s;
  g.lag0 = std::size_t(std::ceil(half_length_s / g.dt_s - 1e-9));
  g.n_t = g.lag0 + std::size_t(std::ceil(duration_s / g.dt_s - 1e-9)) + 1;
  // Two receivers each (the work grows with the receivers; the loads' part is small beside it).
  const std::size_t nr = std::min<std::size_t>(2, n_receivers);
  std::vector<TrackGreen> tracks(places.size(), g);
  std::vector<const TrackGreen*> ptrs;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    tracks[t].track_y_m = places[t].y_m, tracks[t].twin_track_y_m = places[t].twin_y_m;
    tracks[t].receiver_distance_m.assign(nr, 0.0);
    tracks[t].data.assign(g.n_classes() * nr * g.n_x() * kGreenComponents * g.n_t, 0.0f);
    ptrs.push_back(&tracks[t]);
  }
  ConvolutionCase cc = c;
  cc.receiver_names.assign(nr, "r");
  cc.progress = false;
  const double s = seconds_per_call([&] { (void)convolve(ptrs, forces, cc); }, 3, 0.0);
  return s * double(n_receivers) / double(nr);
}

double force_energy_above(const sem::WheelForces& f, const ConvolutionCase& c, double f_hz) {
  check_cover(f, c);
  // The forces' deviation from their static part on a grid fine enough for the file's own sampling.
  double dt_file = c.duration_s;
  for (std::size_t i = 1; i < f.t_s.size(); ++i) dt_file = std::min(dt_file, f.t_s[i] - f.t_s[i - 1]);
  const double dt = std::max(dt_file, c.duration_s / 1e6);
  const auto n = std::size_t(std::floor(c.duration_s / dt)) + 1;
  const std::size_t L = fft_size(n);
  auto in = fftw_buffer<double>(L);
  auto spec = fftw_buffer<fftw_complex>(L / 2 + 1);
  fftw_plan p = fftw_plan_dft_r2c_1d(int(L), in.get(), spec.get(), FFTW_ESTIMATE);
  double above = 0, total = 0;
  for (std::size_t j = 0; j < f.n_wheels(); ++j) {
    std::fill(in.get(), in.get() + L, 0.0);
    const auto& w = f.wheels[j];
    for (std::size_t m = 0; m < n; ++m) {
      const double t = c.t_begin_s + double(m) * dt;
      in[m] = ramp_weight(c, t - c.t_begin_s) * at(f.t_s, w.F_dynamic_N, t);
    }
    fftw_execute(p);
    for (std::size_t q = 1; q < L / 2 + 1; ++q) {
      const double e = spec[q][0] * spec[q][0] + spec[q][1] * spec[q][1];
      total += e;
      if (double(q) / (double(L) * dt) > f_hz) above += e;
    }
  }
  fftw_destroy_plan(p);
  return total > 0 ? above / total : 0.0;
}

}  // namespace roadvib::green
