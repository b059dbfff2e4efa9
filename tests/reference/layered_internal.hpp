// Internal pieces of the layered-soil reference shared by its sources and tests: complex moduli of a
// damped layer, the exact layer / half-space stiffness matrices of the axisymmetric P-SV problem and
// their condensation to the surface (layered_stiffness.cpp).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <complex>
#include <vector>

#include "roadvib/reference/layered.hpp"

namespace roadvib::reference::detail {

using cplx = std::complex<double>;
using Mat2c = Eigen::Matrix2cd;
using Mat4c = Eigen::Matrix4cd;

/// Complex Lame constants lambda (1 + i w beta), mu (1 + i w beta) (C = beta K, exp(+i w t)).
struct ComplexModuli {
  cplx lambda, mu;
};
ComplexModuli complex_moduli(const SoilLayer& layer, cplx omega);

/// Stiffness of one layer of thickness h: external forces (r, z at the top, r, z at the bottom; z DOWN)
/// per displacements at the same degrees of freedom, Hankel-transform amplitudes at wavenumber k.
Mat4c layer_stiffness(const SoilLayer& layer, double k, cplx omega);
/// Stiffness of the half-space below its top surface (r, z; z down).
Mat2c halfspace_stiffness(const SoilLayer& layer, double k, cplx omega);
/// Stiffness of the whole stack at the surface (layers condensed from the half-space up).
Mat2c surface_stiffness(const LayeredHalfSpace& model, double k, cplx omega);

/// Static surface flexibility of a half-space with the top layer's complex moduli times k, i.e. the
/// k -> infinity limit of k F (Boussinesq): {k F_zz, k F_rz} -> {(1 - nu) / mu, -(1 - 2 nu) / (2 mu)}.
std::array<cplx, 2> static_asymptote(const SoilLayer& top, cplx omega);

}  // namespace roadvib::reference::detail

namespace roadvib::reference::detail {

/// Trapezoidal wavenumber grid k_m = m dk, m = 0..M (k_M <= kmax), with the Bessel functions at the
/// receiver distances tabulated once for all frequencies.
/// With a Gaussian load (load_radius_m = a > 0) the weights carry its transform exp(-k^2 a^2 / 4), and
/// static0/static1 the closed forms of int exp(-k^2 a^2 / 4) J_n(k r) dk (1 / r for a point force).
struct WavenumberGrid {
  std::vector<double> k, w;                // nodes and trapezoid weights (times the load's transform)
  std::vector<double> r;                   // distances, m
  std::vector<std::vector<double>> j0, j1; // [distance][node]
  std::vector<double> static0, static1;    // [distance]: int G(k) J0(k r) dk, int G(k) J1(k r) dk
};
WavenumberGrid wavenumber_grid(const std::vector<double>& r_m, double dk_per_m, double kmax_per_m,
                               double load_radius_m = 0);

/// Green's functions (uz up, ur outward, per unit downward force) at the grid's distances.
std::vector<SurfaceGreen> green_on_grid(const LayeredHalfSpace& model, const WavenumberGrid& grid, cplx omega);

/// Settings with every default filled in for distances up to r_max_m, output up to t_end_s and the
/// band up to fmax_hz (fmax_hz used when settings.fmax_hz is 0).
LayeredSettings resolve(const LayeredHalfSpace& model, double r_max_m, double t_end_s, double fmax_hz,
                        LayeredSettings settings);

}  // namespace roadvib::reference::detail
