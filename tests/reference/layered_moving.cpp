// Moving point loads on layered soil by superposition of the point-force impulse response (layered.hpp):
//   v(x_rec, t) = sum_j int F_j(tau) g(|x_rec - x_j(tau)|, t - tau) dtau,
// g(R, t) the surface velocity for a unit downward impulse at distance R, band-limited by
// H(f) = 1 (f <= fpass), (1 + cos(pi (f - fpass) / (fstop - fpass))) / 2 (fpass < f < fstop), 0 above, and
// synthesised from the frequency-domain Green's function at complex frequency (layered_green.cpp) on
// the output grid t = m dt. The horizontal velocity of each load points along x_rec - x_j (radial).
// g is tabulated on a uniform distance grid and interpolated by 4-point Lagrange polynomials; the time
// integral is the rectangle rule on the sample grid (exact for signals band-limited below 1 / (2 dt)).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
#include <string>

#include "layered_internal.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::reference {

using detail::cplx;

std::vector<std::vector<std::array<double, 3>>> moving_load_velocity(const LayeredHalfSpace& model,
                                                                     const MovingLoadCase& c) {
  validate(model);
  const std::size_t Nt = c.samples;
  require(std::isfinite(c.dt_s) && c.dt_s > 0, "dt_s", "sample step must be positive");
  require(Nt >= 2, "samples", "at least two samples");
  require(c.fpass_hz > 0 && c.fstop_hz > c.fpass_hz && c.fstop_hz <= 0.5 / c.dt_s, "fpass_hz/fstop_hz",
          "need 0 < fpass < fstop <= 1 / (2 dt)");
  require(!c.loads.empty() && !c.receivers_m.empty(), "loads/receivers_m", "at least one load and one receiver");
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0;
  for (std::size_t j = 0; j < c.loads.size(); ++j) {
    const auto& L = c.loads[j];
    require(L.force_N.size() == Nt && L.x_m.size() == Nt, "loads[" + std::to_string(j) + "]",
            "force and position need one sample per time step");
    for (const auto& rec : c.receivers_m)
      for (std::size_t k = 0; k < Nt; ++k) {
        const double R = std::hypot(rec[0] - L.x_m[k], rec[1] - L.y_m);
        r_min = std::min(r_min, R), r_max = std::max(r_max, R);
      }
  }
  require(r_min > 0, "receivers_m", "a receiver lies on a load's path (distance 0)");
  if (c.distance_range_m[1] > 0) {
    require(c.distance_range_m[0] > 0 && c.distance_range_m[0] <= r_min && c.distance_range_m[1] >= r_max,
            "distance_range_m", "must be positive and contain every receiver-load distance");
    r_min = c.distance_range_m[0], r_max = c.distance_range_m[1];
  }
  double cs_min = model.layers.front().cs_m_s, cp_max = 0;
  for (const auto& l : model.layers) cs_min = std::min(cs_min, l.cs_m_s), cp_max = std::max(cp_max, l.cp_m_s);

  // Distance grid: a twelfth of the shortest shear wavelength, finer where R is small (the near field
  // varies like 1 / R).
  const double dR = std::min(cs_min / c.fstop_hz / 12.0, r_min / 4.0);
  const double R0 = std::max(r_min - 1.5 * dR, 0.5 * r_min);
  const std::size_t NR = static_cast<std::size_t>(std::ceil((r_max - R0) / dR)) + 3;
  std::vector<double> Rg(NR);
  for (std::size_t i = 0; i < NR; ++i) Rg[i] = R0 + i * dR;

  // Numerical parameters: period 4 x record (exp(eta t) amplifies by at most exp(9.2 / 4)); first source repetition beyond the record's P travel;
  // k_max 6 x the shear wavenumber at fstop (the Ricker checks of the tests use 8 x).
  const double record = (Nt - 1) * c.dt_s;
  LayeredSettings s = c.settings;
  if (s.period_s == 0) s.period_s = 4.0 * record;
  if (s.dk_per_m == 0) s.dk_per_m = 2.0 * std::numbers::pi / (2.0 * Rg.back() + 1.2 * cp_max * record);
  if (s.kmax_per_m == 0) s.kmax_per_m = 6.0 * 2.0 * std::numbers::pi * c.fstop_hz / cs_min;
  s = detail::resolve(model, Rg.back(), record, c.fstop_hz, s);
  const auto grid = detail::wavenumber_grid(Rg, s.dk_per_m, s.kmax_per_m, s.load_radius_m);
  const double T = s.period_s, eta = s.decay_per_period / T, dw = 2.0 * std::numbers::pi / T;
  const int N = static_cast<int>(std::floor(c.fstop_hz * T));

  // Velocity impulse response spectra i w G(R, w) H(f) (times the 1/2 of n = 0).
  std::vector<std::vector<std::array<cplx, 2>>> U(NR, std::vector<std::array<cplx, 2>>(N + 1));
  for (int n = 0; n <= N; ++n) {
    const double f = n / T;
    const double H = f <= c.fpass_hz ? 1.0
                                     : 0.5 * (1.0 + std::cos(std::numbers::pi * (f - c.fpass_hz) /
                                                             (c.fstop_hz - c.fpass_hz)));
    const cplx w(n * dw, -eta);
    const cplx factor = (n == 0 ? 0.5 : 1.0) * H * cplx(0, 1) * w;
    const auto G = detail::green_on_grid(model, grid, w);
    for (std::size_t i = 0; i < NR; ++i) U[i][n] = {factor * G[i].uz, factor * G[i].ur};
  }
  // g[i][m] = {vz, vr} at Rg[i], t = (m - neg) dt: the band limit makes g ring before t = 0 (most where
  // the near field is strong), over about 1 / (fstop - fpass); neg lags of 4 / (fstop - fpass) are kept.
  const std::size_t neg = std::min<std::size_t>(Nt, static_cast<std::size_t>(
                                                        std::ceil(4.0 / ((c.fstop_hz - c.fpass_hz) * c.dt_s))));
  std::vector<std::vector<std::array<double, 2>>> g(NR, std::vector<std::array<double, 2>>(Nt + neg));
  for (std::size_t m = 0; m < Nt + neg; ++m) {
    const double t = (static_cast<double>(m) - static_cast<double>(neg)) * c.dt_s;
    const cplx step = std::exp(cplx(0, dw * t));
    const double scale = std::exp(eta * t) * dw / std::numbers::pi;
    for (std::size_t i = 0; i < NR; ++i) {
      cplx e = 1.0, z = 0, x = 0;
      for (int n = 0; n <= N; ++n, e *= step) z += U[i][n][0] * e, x += U[i][n][1] * e;
      g[i][m] = {scale * z.real(), scale * x.real()};
    }
  }

  std::vector<std::vector<std::array<double, 3>>> out(c.receivers_m.size(),
                                                      std::vector<std::array<double, 3>>(Nt, {0.0, 0.0, 0.0}));
  for (std::size_t q = 0; q < c.receivers_m.size(); ++q) {
    const auto& rec = c.receivers_m[q];
    auto& o = out[q];
    for (const auto& L : c.loads)
      for (std::size_t l = 0; l < Nt; ++l) {
        const double Fdt = L.force_N[l] * c.dt_s;
        if (Fdt == 0) continue;
        const double ex = rec[0] - L.x_m[l], ey = rec[1] - L.y_m, R = std::hypot(ex, ey);
        // 4-point Lagrange interpolation on nodes i-1 .. i+2 around R.
        const double p = (R - R0) / dR;
        const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(std::floor(p)), 1, NR - 3);
        const double u = p - static_cast<double>(i);
        const double w[4] = {-u * (u - 1) * (u - 2) / 6, (u + 1) * (u - 1) * (u - 2) / 2,
                             -(u + 1) * u * (u - 2) / 2, (u + 1) * u * (u - 1) / 6};
        const double cx = ex / R, cy = ey / R;
        for (std::size_t m = l >= neg ? l - neg : 0; m < Nt; ++m) {
          const std::size_t lag = m + neg - l;
          double vz = 0, vr = 0;
          for (int a = 0; a < 4; ++a) vz += w[a] * g[i - 1 + a][lag][0], vr += w[a] * g[i - 1 + a][lag][1];
          o[m][0] += Fdt * vz, o[m][1] += Fdt * vr * cx, o[m][2] += Fdt * vr * cy;
        }
      }
  }
  return out;
}

}  // namespace roadvib::reference
