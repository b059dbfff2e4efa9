// Error of a `lamb` run against the closed form of Lamb's problem (Kausel 2013, tests/reference): relative
// L2 error of the surface vertical and radial velocity per receiver, over two windows: the arrivals' window
// (P arrival - 1.5 / f0 to Rayleigh arrival + 1.5 / f0) and the whole record from t = 0 (the window of the
// SPECFEM3D figures that bench_lamb prints beside its own). For layered or damped soil the same figures
// against the layered-soil reference (wavenumber integration, tests/reference/layered.hpp), the window
// then from the fastest P speed to the Rayleigh speed of the slowest layer.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "roadvib/common/csv.hpp"
#include "roadvib/reference/layered.hpp"

namespace roadvib::lamb {

struct ReceiverTrace {
  std::string name;
  double distance_m;
  const std::vector<double>* vz;  ///< vertical velocity, m/s (up positive)
  const std::vector<double>* vr;  ///< radial velocity (outward), m/s
};

struct LambErrors {
  Table errors;     ///< lamb_error.csv (layered_error.csv)
  Table reference;  ///< lamb_reference.csv (layered_reference.csv)
  double worst_window = 0, worst_record = 0;  ///< worst over receivers and the two components
};

/// Prints one line per receiver to `log`.
LambErrors lamb_errors(double cs_m_s, double cp_m_s, double rho_kg_m3, double f0_hz, double t0_s, double force_N,
                       const std::vector<double>& t_s, const std::vector<ReceiverTrace>& traces, std::ostream& log);

/// The same against the layered-soil reference (any layers, stiffness-proportional damping; a point force, or a
/// Gaussian pressure of radius load_radius_m > 0).
LambErrors layered_errors(const reference::LayeredHalfSpace& soil, double f0_hz, double t0_s, double force_N,
                          const std::vector<double>& t_s, const std::vector<ReceiverTrace>& traces, std::ostream& log,
                          double load_radius_m = 0);

}  // namespace roadvib::lamb
