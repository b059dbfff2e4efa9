// Pekeris (1955), "The seismic surface pulse", Proc. Natl. Acad. Sci. 41, 469-480: vertical surface
// displacement for a step point load, nu = 1/4 (closed form piecewise in tau = t Cs / r: zero before the P
// arrival, then one expression each between P and S, S and Rayleigh, and after the Rayleigh arrival).
// Downward load with w positive down is the same number as upward load with u_z positive up.
#include <cmath>
#include <numbers>

#include "lamb_internal.hpp"
#include "roadvib/reference/lamb.hpp"

namespace roadvib::reference {

double pekeris_uz_dimensionless(double tau) {
  return detail::pekeris_uz(tau, (3.0 + std::sqrt(3.0)) / 4.0 - tau * tau);
}

namespace detail {

double pekeris_uz(double tau, double gamma2_minus_tau2) {
  const double pi = std::numbers::pi, s3 = std::sqrt(3.0);
  const double t2 = tau * tau;
  if (tau <= 1.0 / s3) return 0.0;
  if (tau < 1.0) {
    return (6.0 - s3 / std::sqrt(t2 - 0.25) - std::sqrt(3.0 * s3 + 5.0) / std::sqrt(gamma2_minus_tau2) +
            std::sqrt(3.0 * s3 - 5.0) / std::sqrt(t2 - (3.0 - s3) / 4.0)) /
           (32.0 * pi);
  }
  if (gamma2_minus_tau2 > 0.0) return (6.0 - std::sqrt(3.0 * s3 + 5.0) / std::sqrt(gamma2_minus_tau2)) / (16.0 * pi);
  return 3.0 / (8.0 * pi);
}

}  // namespace detail

}  // namespace roadvib::reference
