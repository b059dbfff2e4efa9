// One horizontal layer of a ground model (soil or road), top first in every list: its thickness and
// material. In a soil list the last layer is the half-space; its thickness is not used (the layer-text
// parsers give it infinity).
#pragma once

#include "roadvib/fem/material.hpp"

namespace roadvib::ground {

struct Layer {
  double thickness_m = 0;  ///< ignored for the half-space (the last soil layer)
  fem::Material material;  ///< its name is the region's name
};

}  // namespace roadvib::ground
