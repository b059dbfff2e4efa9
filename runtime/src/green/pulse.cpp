// The Kaiser-windowed sinc pulse of the Green's-function runs (see the header).
#include "roadvib/green/pulse.hpp"

#include <cmath>
#include <complex>
#include <fmt/format.h>
#include <numbers>

#include "roadvib/common/error.hpp"

namespace roadvib::green {

namespace {

double kaiser_beta(double A) {
  if (A > 50) return 0.1102 * (A - 8.7);
  if (A >= 21) return 0.5842 * std::pow(A - 21, 0.4) + 0.07886 * (A - 21);
  return 0;
}

/// Kaiser's length and beta rules are estimates (the band edges' ripple can exceed the target by ~50 %):
/// the design aims 3 dB below the ripple asked for.
double design_attenuation_db(double ripple) { return -20 * std::log10(ripple) + 3; }

}  // namespace

PulseSpec design_pulse(double f_pass, double f_stop, double ripple) {
  require(std::isfinite(f_pass) && f_pass > 0 && std::isfinite(f_stop) && f_stop > f_pass, "pulse",
          fmt::format("needs 0 < f_pass < f_stop, got f_pass = {:g} Hz, f_stop = {:g} Hz", f_pass, f_stop));
  require(ripple > 0 && ripple < 0.1, "pulse", fmt::format("the ripple must lie in (0, 0.1), got {:g}", ripple));
  PulseSpec p;
  p.f_pass_hz = f_pass, p.f_stop_hz = f_stop, p.ripple = ripple;
  const double A = design_attenuation_db(ripple);
  p.half_length_s = 0.5 * (A - 7.95) / (2.285 * 2 * std::numbers::pi * (f_stop - f_pass));
  return p;
}

double pulse_value(const PulseSpec& p, double tau) {
  const double T = p.half_length_s;
  if (std::abs(tau) > T) return 0;
  const double A = design_attenuation_db(p.ripple), beta = kaiser_beta(A);
  const double fc = 0.5 * (p.f_pass_hz + p.f_stop_hz);
  const double x = 2 * fc * tau;
  const double sinc = x == 0 ? 1.0 : std::sin(std::numbers::pi * x) / (std::numbers::pi * x);
  const double r = tau / T;
  const double w = std::cyl_bessel_i(0.0, beta * std::sqrt(std::max(0.0, 1 - r * r))) / std::cyl_bessel_i(0.0, beta);
  return 2 * fc * sinc * w;
}

double pulse_gain(const PulseSpec& p, double dt, double f) {
  const auto n = static_cast<long>(std::ceil(p.half_length_s / dt));
  double area = 0;
  std::complex<double> P = 0;
  for (long k = -n; k <= n; ++k) {
    const double v = pulse_value(p, double(k) * dt) * dt;
    area += v;
    P += v * std::polar(1.0, -2 * std::numbers::pi * f * double(k) * dt);
  }
  return std::abs(P) / area;
}

}  // namespace roadvib::green
