// The resolution report of the hemisphere's mesh (ground/resolution.hpp): per region its elements' sizes
// from the corner-to-corner edge lengths (an element's size: its longest edge), the highest order of its
// elements, and for an explicit run the Courant number Cp dt / h_min (h_min: its shortest edge; the
// stability limit itself comes from the assembled system, fem/stable_step.hpp, the Courant number says which
// region sets it). Target: nodes per wavelength on the mean element size. Guidance (dispersion analysis of tetrahedra):
// 10 nodes per wavelength give 7.6 % S-wave phase error with 4-node tets (consistent mass) but 0.9 % with
// 10-node tets (h = lambda / 5).
#pragma once

#include "roadvib/ground/resolution.hpp"
#include "roadvib/hemisphere/assembly.hpp"

namespace roadvib::hemisphere {

/// Every region of the mesh (those without elements too); f_ref_hz: the other frequency of the damping
/// ratios; explicit_dt_s > 0: also the Courant number of that step.
ground::ResolutionReport resolution_check(const mesh::GroundMesh& mesh, const RegionMaterials& mats, double fmax_hz,
                                          double f_ref_hz, double min_nodes_per_wavelength = 10.0,
                                          double explicit_dt_s = 0.0);

}  // namespace roadvib::hemisphere
