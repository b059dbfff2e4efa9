// Layered-soil reference: surface response of horizontally layered, damped soil (N layers over a
// half-space) to a vertical point force on the surface, receivers on the surface at distance r; and the
// response to several point loads moving along x by superposition. Independent of the FEM.
//
// Method (see tests/reference/README.md for the derivation):
//  - exact layer and half-space stiffness matrices of the axisymmetric P-SV problem (Kausel and Roesset
//    1981, "Stiffness matrices for layered soils", BSSA 71(6) 1743-1761; Kausel 2006, "Fundamental
//    Solutions in Elastodynamics", ch. 10), built from the four plane-wave solutions of each layer with
//    every exponential written as exp(-nu h), |exp(-nu h)| <= 1 (no overflow in thick layers), condensed
//    from the half-space up to the surface; surface flexibilities F_zz(k, w), F_rz(k, w);
//  - Hankel transforms u_z = (1/2 pi) int F_zz J0(k r) k dk, u_r = (1/2 pi) int F_rz J1(k r) k dk, with the
//    static (k -> infinity) asymptote of the top layer (Boussinesq) taken out and added back in closed form;
//    the remainder summed on a uniform wavenumber grid (Bouchon's discrete wavenumber method, Bouchon 1981,
//    BSSA 71(4) 959-971; Bouchon 2003, Pure Appl. Geophys. 160, 445-465);
//  - complex frequency w - i eta (Phinney 1965, JGR 70, 5107-5123), which moves the poles off the real k
//    axis; back to time by a discrete Fourier sum with the exp(eta t) correction.
//
// Damping: C = beta K per layer (stiffness-proportional), i.e. complex Lame constants lambda (1 + i w beta),
// mu (1 + i w beta) in the exp(+i w t) convention (evaluated at the complex frequency, this is exactly the
// Laplace-domain form of the viscous model).
//
// Conventions as in lamb.hpp: z up, r outward from the load; the Ricker force of the `lamb` executable
// points DOWN and is taken to act at all times; surface_green is per unit DOWNWARD force.
#pragma once

#include <array>
#include <complex>
#include <vector>

namespace roadvib::reference {

/// One soil layer; in LayeredHalfSpace::layers the last one is the half-space (its thickness unused).
struct SoilLayer {
  double thickness_m = 0;
  double cs_m_s = 0, cp_m_s = 0, rho_kg_m3 = 0;
  double beta_s = 0;  ///< stiffness-proportional damping coefficient C = beta K, s
};

struct LayeredHalfSpace {
  std::vector<SoilLayer> layers;  ///< top first; last = half-space
};

/// Numerical parameters of the wavenumber / frequency integration; 0 selects the default noted.
struct LayeredSettings {
  double period_s = 0;            ///< T: frequency step 1/T and time period (0: 4 x the latest output time)
  double decay_per_period = 9.2;  ///< eta T: wrap-around of the periodic time signal damped by exp(-eta T)
  double dk_per_m = 0;            ///< wavenumber step (0: 2 pi / L, L = 2 r_max + cp_max T)
  double kmax_per_m = 0;          ///< highest wavenumber (0: 8 x 2 pi f_max / cs_min)
  double fmax_hz = 0;             ///< highest frequency summed (0: 5 f0 for the Ricker)
  /// The load's spread: 0, a point force; a > 0, a Gaussian surface pressure F exp(-r^2 / a^2) / (pi a^2) of the
  /// same total force, whose Hankel transform is F exp(-k^2 a^2 / 4) (a smooth source, for convergence studies).
  double load_radius_m = 0;
};

/// Surface displacement per unit DOWNWARD point force at distance r (m/N), complex amplitudes in the
/// exp(+i w t) convention: uz positive up, ur positive outward. omega may be complex with Im omega <= 0
/// (omega - i eta); with Im omega = 0 the poles on the real axis are not resolved, use eta > 0.
struct SurfaceGreen {
  std::complex<double> uz;
  std::complex<double> ur;
};

/// InputError (naming the layer) unless every layer has positive finite speeds, density, thickness
/// (half-space excepted), beta >= 0 and 0 <= Poisson ratio < 0.5.
void validate(const LayeredHalfSpace& model);

/// Green's function at the distances r_m (> 0) for one complex frequency; dk_per_m and kmax_per_m must
/// be positive here (no defaults: they depend on the time window). load_radius_m as in LayeredSettings.
std::vector<SurfaceGreen> surface_green(const LayeredHalfSpace& model, const std::vector<double>& r_m,
                                        std::complex<double> omega, double dk_per_m, double kmax_per_m,
                                        double load_radius_m = 0);

/// Surface flexibility of the stack at one (k, omega) (m^3/N in the Hankel-transform normalisation of
/// the header; index 0 radial, 1 vertical, z DOWN here, r outward): [F_rr F_rz; F_zr F_zz]. For tests.
std::array<std::complex<double>, 4> surface_flexibility(const LayeredHalfSpace& model, double k_per_m,
                                                        std::complex<double> omega);

/// The settings actually used for a Ricker run (defaults filled in), for printing.
LayeredSettings resolved_settings(const LayeredHalfSpace& model, const std::vector<double>& r_m, double f0_hz,
                                  const std::vector<double>& t_s, LayeredSettings settings = {});

/// Surface velocity (vz up, vr outward), m/s, at each time t_s for each distance r_m[i], for the downward
/// Ricker force F(t) = F0 (1 - 2 pi^2 f0^2 (t - t0)^2) exp(-pi^2 f0^2 (t - t0)^2) of lamb_ricker_velocity.
/// result[i][k] = {vz, vr} at r_m[i], t_s[k].
std::vector<std::vector<std::array<double, 2>>> layered_ricker_velocity(
    const LayeredHalfSpace& model, const std::vector<double>& r_m, double f0_hz, double t0_s, double force_N,
    const std::vector<double>& t_s, LayeredSettings settings = {});

/// Same, displacement (uz up, ur outward), m.
std::vector<std::vector<std::array<double, 2>>> layered_ricker_displacement(
    const LayeredHalfSpace& model, const std::vector<double>& r_m, double f0_hz, double t0_s, double force_N,
    const std::vector<double>& t_s, LayeredSettings settings = {});

// ---- moving loads by superposition ---------------------------------------------------------------

/// A point load on the surface at (x_m[k], y_m) at time k dt, DOWNWARD force force_N[k] (samples on the
/// grid of MovingLoadCase::dt_s, same length as the record).
struct MovingPointLoad {
  std::vector<double> force_N;
  std::vector<double> x_m;
  double y_m = 0;
};

struct MovingLoadCase {
  double dt_s = 0;                          ///< sample step of the forces, positions and output
  std::size_t samples = 0;                  ///< record length in samples (t = 0 .. (samples - 1) dt)
  double fpass_hz = 0;                      ///< Green's function kept unchanged up to fpass_hz ...
  double fstop_hz = 0;                      ///< ... cosine taper to zero at fstop_hz (< 1 / (2 dt))
  std::vector<MovingPointLoad> loads;
  std::vector<std::array<double, 2>> receivers_m;  ///< surface receivers (x, y)
  /// Distances tabulated {min, max}, m ({0, 0}: the range of the loads' distances; give it to compare
  /// runs on the same grid, e.g. for superposition).
  std::array<double, 2> distance_range_m{0.0, 0.0};
  LayeredSettings settings;  ///< 0: period 4 x record, dk 2 pi / (2 R_max + 1.2 cp_max record), kmax 6 x 2 pi fstop / cs_min
};

/// Velocity at each receiver, m/s: result[receiver][k] = {vz up, vx, vy} at t = k dt, the response to the
/// loads' force histories band-limited to fstop_hz:
///   v(t) = sum_j int F_j(tau) g(|x_rec - x_j(tau)|, t - tau) dtau,
/// g the band-limited point-force impulse response tabulated on a distance grid (cubic interpolation,
/// see below) and summed by the rectangle rule on the sample grid (exact for band-limited
/// signals below the Nyquist frequency). Distance grid step min(lambda_S(fstop) / 12, R_min / 4); a receiver
/// on a load's path (R = 0) is an InputError.
std::vector<std::vector<std::array<double, 3>>> moving_load_velocity(const LayeredHalfSpace& model,
                                                                     const MovingLoadCase& c);

}  // namespace roadvib::reference
