// The resolution report of a spectral-element box (ground/resolution.hpp): per region its elements' sizes
// (an element's size: its longest edge), order N and the Courant number Cp dt / (dx_GLL h_min) of the step,
// dx_GLL the smallest GLL interval of the reference edge; target 5 GLL points per shear wavelength on the
// largest element. Void elements and those wholly inside the absorbing layer (where the waves are being damped
// out and the elements grow on purpose) are left out; a layered element counts once in every region of its GLL
// levels.
#pragma once

#include <cstdint>
#include <vector>

#include "roadvib/ground/resolution.hpp"
#include "roadvib/sem/elastic_box.hpp"

namespace roadvib::sem {

/// f_ref_hz: the other frequency of the damping ratios. With `fine` (one flag per element) the flagged
/// elements' Courant number uses dt / substeps.
ground::ResolutionReport box_resolution(const ElasticBox& box, double fmax_hz, double f_ref_hz, double dt_s,
                                        const std::vector<std::uint8_t>* fine = nullptr, int substeps = 1);

}  // namespace roadvib::sem
