// The resolution check printed before stepping: per region, elements and nodes per shear
// wavelength lambda_S = Cs / f_max, from the corner-to-corner edge lengths of its elements. Guidance
// (dispersion analysis of tetrahedra): 10 nodes per wavelength give 7.6 % S-wave phase error with 4-node
// tets (consistent mass) but 0.9 % with 10-node tets (h = lambda / 5). For an explicit run also the Courant number
// Cp dt / h_min per region (h_min: its shortest corner-to-corner edge); the stability limit itself comes from
// the assembled system (fem/stable_step.hpp), the Courant number says which region sets it.
#pragma once

#include <string>
#include <vector>

#include "roadvib/hemisphere/assembly.hpp"

namespace roadvib::hemisphere {

struct RegionResolution {
  std::string region;
  std::size_t n_elements = 0;
  double cs_m_s = 0, wavelength_m = 0;
  double cp_m_s = 0;
  double h_mean_m = 0, h_max_m = 0;        ///< mean and largest element edge length [m]
  double h_min_m = 0;                      ///< shortest element edge [m]
  double courant = 0;                      ///< Cp dt / h_min for an explicit run, 0 otherwise
  int order = 1;                           ///< highest polynomial order of the region's elements
  double elements_per_wavelength = 0;      ///< lambda / h_mean
  double nodes_per_wavelength = 0;         ///< order * lambda / h_mean
  double nodes_per_wavelength_worst = 0;   ///< order * lambda / h_max
  bool coarse = false;                     ///< nodes_per_wavelength below min_nodes_per_wavelength
};

/// explicit_dt_s > 0: also the Courant number of that step.
std::vector<RegionResolution> resolution_check(const mesh::GroundMesh& mesh, const RegionMaterials& mats,
                                               double fmax_hz, double min_nodes_per_wavelength = 10.0,
                                               double explicit_dt_s = 0.0);

/// The table as printed lines (with the Courant numbers where computed), a WARNING line per coarse region.
std::vector<std::string> format_resolution(const std::vector<RegionResolution>& res, double fmax_hz,
                                           double min_nodes_per_wavelength = 10.0);

}  // namespace roadvib::hemisphere
