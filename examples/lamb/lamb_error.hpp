// Error of a `lamb` run against the closed form of Lamb's problem (Kausel 2013, tests/reference): relative
// L2 error of the surface vertical and radial velocity per receiver, over two windows: the arrivals' window
// (P arrival - 1.5 / f0 to Rayleigh arrival + 1.5 / f0) and the whole record from t = 0 (the window of the
// SPECFEM3D figures that bench_lamb prints beside its own).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "roadvib/common/csv.hpp"

namespace roadvib::lamb {

struct ReceiverTrace {
  std::string name;
  double distance_m;
  const std::vector<double>* vz;  ///< vertical velocity, m/s (up positive)
  const std::vector<double>* vr;  ///< radial velocity (outward), m/s
};

struct LambErrors {
  Table errors;     ///< lamb_error.csv
  Table reference;  ///< lamb_reference.csv
  double worst_window = 0, worst_record = 0;  ///< worst over receivers and the two components
};

/// Prints one line per receiver to `log`.
LambErrors lamb_errors(double cs_m_s, double cp_m_s, double rho_kg_m3, double f0_hz, double t0_s, double force_N,
                       const std::vector<double>& t_s, const std::vector<ReceiverTrace>& traces, std::ostream& log);

}  // namespace roadvib::lamb
