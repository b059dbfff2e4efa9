// The resolution report printed before stepping, the same on both routes: per region the elements and
// points (element nodes or GLL points) per shear wavelength lambda_S = Cs / f_max, the Courant number of an
// explicit step and the damping ratios xi(f) = beta pi f of C = beta K (paper eq. 2). Each route supplies
// its figures (element sizes, orders, Courant numbers); the derived figures, the text and the warnings are
// here. Element size: an element's longest edge; lambda_S / h per region from the mean and the largest.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "roadvib/fem/material.hpp"

namespace roadvib::ground {

struct RegionResolution {
  fem::Material material;      ///< the region's name, wave speeds and damping
  std::size_t n_elements = 0;  ///< 0: the region is not printed
  int order = 1;               ///< highest polynomial order of its elements (order intervals per element edge)
  double h_min_m = 0;          ///< shortest element edge
  double h_mean_m = 0;         ///< mean element size
  double h_max_m = 0;          ///< largest element size
  double courant = 0;          ///< Courant number of the explicit step (the route's measure); 0: implicit

  double wavelength_m(double fmax_hz) const { return material.cs_m_s() / fmax_hz; }
  double elements_per_wavelength(double fmax_hz) const { return wavelength_m(fmax_hz) / h_mean_m; }
  /// order lambda_S / h_mean
  double points_per_wavelength(double fmax_hz) const { return order * wavelength_m(fmax_hz) / h_mean_m; }
  /// order lambda_S / h_max
  double points_per_wavelength_worst(double fmax_hz) const { return order * wavelength_m(fmax_hz) / h_max_m; }
};

struct ResolutionReport {
  double fmax_hz = 0;
  double f_ref_hz = 0;              ///< the other frequency of the damping ratios (source or loss-factor frequency)
  std::string elements;             ///< what the elements are, e.g. "spectral elements of order 4"
  double target_points_per_wavelength = 5;
  bool target_on_largest = true;    ///< the target holds for the largest element (else for the mean size)
  double dt_s = 0;                  ///< explicit step; 0: implicit (no Courant numbers)
  int substeps = 1;                 ///< local time stepping: substeps of the fine elements
  std::vector<RegionResolution> regions;

  /// The points per wavelength the target is checked on (worst or mean, target_on_largest).
  double checked_points_per_wavelength(const RegionResolution& r) const;
  bool coarse(const RegionResolution& r) const { return checked_points_per_wavelength(r) < target_points_per_wavelength; }
};

/// The report as printed lines: a header "resolution check at f_max = ...", a table of the regions with
/// elements, a line naming the coarsest region.
std::vector<std::string> format_resolution(const ResolutionReport& report);

/// One warning per region below the target, naming the frequency up to which its resolution holds.
std::vector<std::string> resolution_warnings(const ResolutionReport& report);

}  // namespace roadvib::ground
