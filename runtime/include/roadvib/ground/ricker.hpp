// The Ricker wavelet, the source time function of the point-load runs (Lamb's problem on either route).
#pragma once

namespace roadvib::ground {

/// F0 (1 - 2 pi^2 f0^2 (t - t0)^2) exp(-pi^2 f0^2 (t - t0)^2): the negated second derivative of a Gaussian
/// (the "Mexican hat"), peak F0 at t = t0, its amplitude spectrum peaking at f0 (Ricker, The form and laws of
/// propagation of seismic wavelets, Geophysics 18 (1953) 10-40).
double ricker(double t_s, double f0_hz, double t0_s, double F0);

}  // namespace roadvib::ground
