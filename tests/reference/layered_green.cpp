// Surface Green's functions of layered damped soil by wavenumber integration, and the Ricker responses
// by a discrete Fourier sum at complex frequency (see layered.hpp for the method and sources).
//
// Hankel pair (point force P down at r = 0, surface traction -P delta(r) / (2 pi r) in z-down terms):
//   u_z(r) = (P / 2 pi) int_0^inf F_zz(k) J0(k r) k dk,   u_r(r) = (P / 2 pi) int_0^inf F_rz(k) J1(k r) k dk,
// F = K_surface^{-1}. k F -> A (static asymptote, layered_stiffness.cpp) as k -> infinity, so
//   int F J_n k dk = int (k F - A) J_n dk + A / r       (int_0^inf J_n(k r) dk = 1 / r, n = 0, 1),
// and the remainder, which decays like k^-2 (times J_n), is summed by the trapezoidal rule k_m = m dk
// with the Euler-Maclaurin correction at k = 0 (green_on_grid)
// (Bouchon 1981: the discrete sum is the field of the source repeated on circles of radius n L, L = 2 pi / dk;
// L is chosen so that the first repetition arrives after the last output time).
// Time domain (exp(+i w t)): with w_n = n dw - i eta, dw = 2 pi / T,
//   u(t) = exp(eta t) (dw / pi) Re sum_n' U(w_n) exp(i n dw t)     (n = 0 weighted 1/2),
// exact for the causal response made T-periodic, whose wrap-around is damped by exp(-eta T) (Phinney 1965).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "layered_internal.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::reference {

using detail::cplx;

void validate(const LayeredHalfSpace& model) {
  require(!model.layers.empty(), "layers", "at least the half-space is needed");
  for (std::size_t i = 0; i < model.layers.size(); ++i) {
    const auto& l = model.layers[i];
    const std::string item = "layer " + std::to_string(i + 1);
    const bool halfspace = i + 1 == model.layers.size();
    require(halfspace || (std::isfinite(l.thickness_m) && l.thickness_m > 0), item,
            "thickness must be positive and finite");
    require(std::isfinite(l.cs_m_s) && l.cs_m_s > 0 && std::isfinite(l.rho_kg_m3) && l.rho_kg_m3 > 0, item,
            "cs and rho must be positive");
    require(std::isfinite(l.cp_m_s) && l.cp_m_s >= std::sqrt(2.0) * l.cs_m_s, item,
            "cp >= sqrt(2) cs needed (Poisson ratio in [0, 0.5))");
    require(std::isfinite(l.beta_s) && l.beta_s >= 0, item, "beta must be >= 0");
  }
}

namespace detail {

WavenumberGrid wavenumber_grid(const std::vector<double>& r_m, double dk, double kmax, double load_radius_m) {
  require(std::isfinite(dk) && dk > 0, "dk_per_m", "wavenumber step must be positive");
  require(std::isfinite(kmax) && kmax > dk, "kmax_per_m", "highest wavenumber must exceed the step");
  const double radius = load_radius_m;
  require(std::isfinite(radius) && radius >= 0, "load_radius_m", "the load's radius must be >= 0");
  WavenumberGrid g;
  const int M = static_cast<int>(std::floor(kmax / dk));
  for (int m = 0; m <= M; ++m) {
    const double k = m * dk;
    g.k.push_back(k);
    g.w.push_back((m == 0 || m == M ? 0.5 * dk : dk) * std::exp(-0.25 * k * k * radius * radius));
  }
  g.r = r_m;
  for (double r : r_m) {
    require(std::isfinite(r) && r > 0, "r_m", "receiver distances must be positive");
    // The static part in closed form (Gradshteyn and Ryzhik 6.618.1 and 6.618.4 with alpha = a^2 / 4):
    //   int exp(-alpha k^2) J0(k r) dk = (1/2) sqrt(pi / alpha) exp(-x) I0(x), x = r^2 / (8 alpha) = r^2 / (2 a^2),
    //   int exp(-alpha k^2) J1(k r) dk = (1 - exp(-r^2 / (4 alpha))) / r;   both 1 / r for a = 0.
    if (radius == 0) {
      g.static0.push_back(1 / r), g.static1.push_back(1 / r);
    } else {
      const double x = r * r / (2 * radius * radius);
      // exp(-x) I0(x), by its asymptotic series (Abramowitz and Stegun 9.7.1) where I0 would overflow.
      const double scaled_i0 = x < 500 ? std::exp(-x) * std::cyl_bessel_i(0.0, x)
                                       : (1 + 1 / (8 * x) + 9 / (128 * x * x)) / std::sqrt(2 * std::numbers::pi * x);
      g.static0.push_back(std::sqrt(std::numbers::pi) / radius * scaled_i0);
      g.static1.push_back(-std::expm1(-r * r / (radius * radius)) / r);
    }
    std::vector<double> a(g.k.size()), b(g.k.size());
    for (std::size_t m = 0; m < g.k.size(); ++m) {
      a[m] = std::cyl_bessel_j(0.0, g.k[m] * r);
      b[m] = std::cyl_bessel_j(1.0, g.k[m] * r);
    }
    g.j0.push_back(std::move(a));
    g.j1.push_back(std::move(b));
  }
  return g;
}

std::vector<SurfaceGreen> green_on_grid(const LayeredHalfSpace& model, const WavenumberGrid& g, cplx omega) {
  const auto A = static_asymptote(model.layers.front(), omega);
  const std::size_t M = g.k.size(), R = g.r.size();
  std::vector<cplx> rz(M), rr(M);  // weighted remainders w (k F - A)
  cplx fzz0 = 0;
  for (std::size_t m = 0; m < M; ++m) {
    const Mat2c F = surface_stiffness(model, g.k[m], omega).inverse();
    if (m == 0) fzz0 = F(1, 1);
    rz[m] = g.w[m] * (g.k[m] * F(1, 1) - A[0]);
    rr[m] = g.w[m] * (g.k[m] * F(0, 1) - A[1]);
  }
  std::vector<SurfaceGreen> out(R);
  const double inv2pi = 0.5 / std::numbers::pi;
  for (std::size_t i = 0; i < R; ++i) {
    cplx sz = 0, sr = 0;
    for (std::size_t m = 0; m < M; ++m) sz += rz[m] * g.j0[i][m], sr += rr[m] * g.j1[i][m];
    // Euler-Maclaurin end correction at k = 0, + (dk^2 / 12) f'(0): f = (k F_zz - A_z) J0(k r) has
    // f'(0) = F_zz(0); f = (k F_rz - A_r) J1(k r) has f'(0) = -A_r r / 2 (k F_rz is even in k, J1'(0) = r/2).
    // Without it the sum errs by O(dk^2) (the integrand's odd extension has a kink at k = 0).
    // A Gaussian load leaves both unchanged (its transform has G(0) = 1, G'(0) = 0).
    const double dk = g.k[1], r = g.r[i];
    sz += dk * dk / 12.0 * fzz0;
    sr += dk * dk / 12.0 * (-0.5 * A[1] * r);
    // z down in F; the result is given with z up.
    out[i] = {-inv2pi * (sz + A[0] * g.static0[i]), inv2pi * (sr + A[1] * g.static1[i])};
  }
  return out;
}

LayeredSettings resolve(const LayeredHalfSpace& model, double r_max, double t_end, double fmax,
                        LayeredSettings s) {
  validate(model);
  require(std::isfinite(t_end) && t_end > 0, "t_s", "the latest output time must be positive");
  double cp_max = 0, cs_min = model.layers.front().cs_m_s;
  for (const auto& l : model.layers) cp_max = std::max(cp_max, l.cp_m_s), cs_min = std::min(cs_min, l.cs_m_s);
  if (s.fmax_hz == 0) s.fmax_hz = fmax;
  if (s.period_s == 0) s.period_s = 4.0 * t_end;
  // First repetition of the source (Bouchon 1981) at L - r_max from the farthest receiver: its P wave
  // arrives after the period T, so that it reaches the output window only wrapped around (damped by
  // exp(-eta T)).
  if (s.dk_per_m == 0) s.dk_per_m = 2.0 * std::numbers::pi / (2.0 * r_max + cp_max * s.period_s);
  if (s.kmax_per_m == 0) s.kmax_per_m = 8.0 * 2.0 * std::numbers::pi * s.fmax_hz / cs_min;
  require(std::isfinite(s.period_s) && s.period_s > t_end, "period_s", "period must exceed the latest output time");
  require(std::isfinite(s.decay_per_period) && s.decay_per_period > 0, "decay_per_period", "must be positive");
  require(std::isfinite(s.fmax_hz) && s.fmax_hz > 0, "fmax_hz", "must be positive");
  require(std::isfinite(s.load_radius_m) && s.load_radius_m >= 0, "load_radius_m", "must be >= 0");
  return s;
}

}  // namespace detail

std::vector<SurfaceGreen> surface_green(const LayeredHalfSpace& model, const std::vector<double>& r_m,
                                        std::complex<double> omega, double dk, double kmax, double load_radius_m) {
  validate(model);
  require(omega.imag() <= 0 && std::isfinite(omega.real()), "omega", "Im omega must be <= 0");
  return detail::green_on_grid(model, detail::wavenumber_grid(r_m, dk, kmax, load_radius_m), omega);
}

std::array<std::complex<double>, 4> surface_flexibility(const LayeredHalfSpace& model, double k,
                                                        std::complex<double> omega) {
  validate(model);
  const detail::Mat2c F = detail::surface_stiffness(model, k, omega).inverse();
  return {F(0, 0), F(0, 1), F(1, 0), F(1, 1)};
}

namespace {

double latest(const std::vector<double>& t) {
  double m = 0;
  for (double x : t) {
    require(std::isfinite(x), "t_s", "times must be finite");
    m = std::max(m, x);
  }
  return m;
}

double farthest(const std::vector<double>& r) {
  double m = 0;
  for (double x : r) m = std::max(m, x);
  return m;
}

std::vector<std::vector<std::array<double, 2>>> ricker(const LayeredHalfSpace& model, const std::vector<double>& r,
                                                       double f0, double t0, double F0, const std::vector<double>& t,
                                                       LayeredSettings settings, bool velocity) {
  require(std::isfinite(f0) && f0 > 0, "f0_hz", "Ricker frequency must be positive");
  require(std::isfinite(t0) && std::isfinite(F0), "t0_s/force_N", "must be finite");
  const LayeredSettings s = detail::resolve(model, farthest(r), latest(t), 5.0 * f0, settings);
  const auto grid = detail::wavenumber_grid(r, s.dk_per_m, s.kmax_per_m, s.load_radius_m);
  const double T = s.period_s, eta = s.decay_per_period / T, dw = 2.0 * std::numbers::pi / T;
  const int N = static_cast<int>(std::floor(s.fmax_hz * T));
  // Ricker spectrum (exp(-i w t) transform, entire in w): F0 sqrt(pi / a) (w^2 / 2a) exp(-w^2 / 4a - i w t0),
  // a = pi^2 f0^2.
  const double a = std::numbers::pi * std::numbers::pi * f0 * f0;
  std::vector<std::vector<std::array<cplx, 2>>> U(r.size(), std::vector<std::array<cplx, 2>>(N + 1));
  for (int n = 0; n <= N; ++n) {
    const cplx w(n * dw, -eta);
    const cplx spec = F0 * std::sqrt(std::numbers::pi / a) * (w * w / (2.0 * a)) *
                      std::exp(-w * w / (4.0 * a) - cplx(0, 1) * w * t0);
    const cplx factor = (n == 0 ? 0.5 : 1.0) * spec * (velocity ? cplx(0, 1) * w : cplx(1.0));
    const auto G = detail::green_on_grid(model, grid, w);
    for (std::size_t i = 0; i < r.size(); ++i) U[i][n] = {factor * G[i].uz, factor * G[i].ur};
  }
  std::vector<std::vector<std::array<double, 2>>> out(r.size(), std::vector<std::array<double, 2>>(t.size()));
  for (std::size_t k = 0; k < t.size(); ++k) {
    const cplx step = std::exp(cplx(0, dw * t[k]));
    const double scale = std::exp(eta * t[k]) * dw / std::numbers::pi;
    for (std::size_t i = 0; i < r.size(); ++i) {
      cplx e = 1.0, z = 0, x = 0;
      for (int n = 0; n <= N; ++n, e *= step) z += U[i][n][0] * e, x += U[i][n][1] * e;
      out[i][k] = {scale * z.real(), scale * x.real()};
    }
  }
  return out;
}

}  // namespace

LayeredSettings resolved_settings(const LayeredHalfSpace& model, const std::vector<double>& r, double f0,
                                  const std::vector<double>& t, LayeredSettings settings) {
  return detail::resolve(model, farthest(r), latest(t), 5.0 * f0, settings);
}

std::vector<std::vector<std::array<double, 2>>> layered_ricker_velocity(
    const LayeredHalfSpace& model, const std::vector<double>& r, double f0, double t0, double F0,
    const std::vector<double>& t, LayeredSettings settings) {
  return ricker(model, r, f0, t0, F0, t, settings, true);
}

std::vector<std::vector<std::array<double, 2>>> layered_ricker_displacement(
    const LayeredHalfSpace& model, const std::vector<double>& r, double f0, double t0, double F0,
    const std::vector<double>& t, LayeredSettings settings) {
  return ricker(model, r, f0, t0, F0, t, settings, false);
}

}  // namespace roadvib::reference
