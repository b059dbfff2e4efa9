// Lamb's problem reference: surface response of a homogeneous elastic half-space to a vertical point
// force at the surface, receiver on the surface at distance r (closed forms, independent of the FEM).
//
// Conventions: z up, r outward from the load. Step responses are for an UPWARD unit step force H(t)
// (Kausel 2013, "Lamb's problem at its simplest", Proc. R. Soc. A 469: 20120462, sign convention of his
// section 2). Ricker responses are for the DOWNWARD force of the `lamb` executable,
// F(t) = F0 (1 - 2 pi^2 f0^2 (t - t0)^2) exp(-pi^2 f0^2 (t - t0)^2) pointing along -z, taken to act at all
// times (its value at t = 0, F0 (1 - 2 pi^2 f0^2 t0^2) exp(-pi^2 f0^2 t0^2), is the error made by a
// solver that switches it on at t = 0; below 1e-6 F0 for t0 >= 1.35 / f0).
#pragma once

#include <array>
#include <vector>

namespace roadvib::reference {

/// Homogeneous isotropic elastic half-space. Poisson ratio in [0, 0.5) <=> cp >= sqrt(2) cs.
struct HalfSpace {
  double cs_m_s;
  double cp_m_s;
  double rho_kg_m3;
};

/// Surface displacement (vertical up, radial outward) for a unit upward step force.
struct LambStep {
  double uz;
  double ur;
};

/// Arrival times of the P, S and Rayleigh waves at distance r, seconds.
struct LambArrivals {
  double p_s;
  double s_s;
  double rayleigh_s;
};

/// Poisson ratio from the wave speeds; InputError (naming the item) unless 0 <= nu < 0.5, speeds and
/// density positive and finite.
double poisson_ratio(const HalfSpace& hs);

/// Rayleigh wave speed over shear wave speed, from the real root of the Rayleigh cubic (Kausel eq. 2.4).
double rayleigh_speed_ratio(double poisson);

LambArrivals lamb_arrivals(const HalfSpace& hs, double r_m);

// ---- dimensionless step responses: tau = t cs / r, displacement in units of P / (mu r) ------------

/// Kausel (2013) closed forms, any Poisson ratio in [0, 0.5). Upward load, up/outward positive.
/// Both components are singular like |tau - tau_R|^{-1/2} at the Rayleigh arrival (vertical from the
/// left, radial from the right); exactly at tau_R the vertical returns its right-hand value
/// (1 - nu)/(2 pi) and the radial +infinity. Radial for tau > tau_R: see lamb_kausel.cpp (the pole-only
/// form of the published MATLAB port is corrected).
LambStep lamb_step_dimensionless(double poisson, double tau);

/// Pekeris (1955) vertical displacement for nu = 1/4: same convention as above.
double pekeris_uz_dimensionless(double tau);

/// Independent numerical Cagniard-de Hoop evaluation (double integral reduced to one integral over the
/// transverse slowness q, tanh-sinh quadrature, principal value at the Rayleigh pole). Slow (about 1e3
/// integrand evaluations per call); for checks only. Accurate to about 1e-10 away from tau_R.
LambStep cagniard_step_dimensionless(double poisson, double tau);

// ---- dimensional responses --------------------------------------------------------------------------

/// Displacement per unit upward step force (m/N) at distance r_m and time t_s (Kausel closed forms).
LambStep lamb_step_response(const HalfSpace& hs, double r_m, double t_s);

/// Which closed form supplies the step response in the Ricker convolutions.
enum class StepModel { kausel, pekeris };

/// Ricker source (downward, see top of file) convolved with the step response:
/// u(t) = -integral G_step(t - s) F'(s) ds. Returns (uz, ur) in metres at each time t_s.
/// Quadrature: composite Gauss-Legendre between the P, S and Rayleigh arrivals, graded (in the square
/// root of the distance) towards the S and Rayleigh arrivals, so the inverse-square-root singularity
/// there is integrated to about 1e-10 of the peak.
std::vector<std::array<double, 2>> lamb_ricker_displacement(const HalfSpace& hs, double r_m,
                                                            double f0_hz, double t0_s, double force_N,
                                                            const std::vector<double>& t_s,
                                                            StepModel model = StepModel::kausel);

/// Velocity (vz, vr) in m/s: v(t) = -integral G_step(t - s) F''(s) ds (exact time derivative of the above).
std::vector<std::array<double, 2>> lamb_ricker_velocity(const HalfSpace& hs, double r_m, double f0_hz,
                                                        double t0_s, double force_N,
                                                        const std::vector<double>& t_s,
                                                        StepModel model = StepModel::kausel);

/// Relative L2 error sqrt(sum (num - ref)^2) / sqrt(sum ref^2) over the samples with
/// t_begin_s <= t <= t_end_s. InputError on size mismatch, empty window or zero reference there.
double relative_l2_error(const std::vector<double>& t_s, const std::vector<double>& numerical,
                         const std::vector<double>& reference, double t_begin_s, double t_end_s);

}  // namespace roadvib::reference
