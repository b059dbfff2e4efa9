// The Ricker wavelet (see ricker.hpp).
#include "roadvib/ground/ricker.hpp"

#include <cmath>
#include <numbers>

namespace roadvib::ground {

double ricker(double t, double f0, double t0, double F0) {
  const double a = std::numbers::pi * std::numbers::pi * f0 * f0 * (t - t0) * (t - t0);
  return F0 * (1 - 2 * a) * std::exp(-a);
}

}  // namespace roadvib::ground
