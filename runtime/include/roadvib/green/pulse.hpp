// The band-limited impulse that loads a Green's-function run: a Kaiser-windowed sinc (the window method of
// FIR filter design; Kaiser, "Nonrecursive digital filter design using the I0-sinh window function", 1974;
// Oppenheim and Schafer, Discrete-Time Signal Processing, 3rd ed., section 7.6). Its spectrum is 1 within
// +-ripple from 0 to f_pass and below ripple beyond f_stop. A response to it is therefore the impulse
// response low-passed by that spectrum, and convolving it with a force F gives the response to F filtered
// the same way: exact below f_pass, where the ground model is resolved, and nothing of F beyond f_stop.
#pragma once

#include "roadvib/green/track_green.hpp"

namespace roadvib::green {

/// The pulse for f_pass, f_stop and ripple (f_stop > f_pass > 0, 0 < ripple < 0.1): Kaiser's design rules,
/// attenuation A = -20 log10(ripple) + 3 dB (a margin on the rules' estimate), beta = 0.1102 (A - 8.7) (A > 50; 0.5842 (A - 21)^0.4 + 0.07886 (A - 21)
/// for 21 <= A <= 50), length (A - 7.95) / (2.285 * 2 pi (f_stop - f_pass)) in seconds; cut-off midway.
/// Sets half_length_s. InputError naming "pulse" on bad bounds.
PulseSpec design_pulse(double f_pass_hz, double f_stop_hz, double ripple = 1e-3);

/// Value at time tau from the pulse's centre, 1/s (zero for |tau| > half_length); unnormalised: the run
/// scales its samples to unit area (sum of p(t_n) dt = 1).
double pulse_value(const PulseSpec& p, double tau_s);

/// |P(f)| of the pulse sampled at dt with unit discrete area (for tests and reports).
double pulse_gain(const PulseSpec& p, double dt_s, double f_hz);

}  // namespace roadvib::green
