// One horizontal layer of a ground model (soil or road), top first in every list: its thickness and
// material. In a soil list the last layer is the half-space; its thickness is not used (the layer-text
// parsers give it infinity).
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "roadvib/fem/material.hpp"

namespace roadvib::ground {

struct Layer {
  double thickness_m = 0;  ///< ignored for the half-space (the last soil layer)
  fem::Material material;  ///< its name is the region's name
};

/// z of the interfaces between the layers, top first (negative; none for a half-space alone).
inline std::vector<double> interface_z(const std::vector<Layer>& layers) {
  std::vector<double> z;
  double top = 0;
  for (std::size_t i = 0; i + 1 < layers.size(); ++i) z.push_back(top -= layers[i].thickness_m);
  return z;
}

/// Index of the layer (top first, the last the half-space) that holds depth z (z <= 0, the surface at 0).
inline std::size_t layer_at(const std::vector<Layer>& layers, double z_m) {
  double top = 0;
  std::size_t i = 0;
  for (; i + 1 < layers.size(); ++i) {
    if (z_m > top - layers[i].thickness_m) break;
    top -= layers[i].thickness_m;
  }
  return i;
}

/// The slowest shear speed of the layers, m/s (infinity for none).
inline double slowest_shear_speed(const std::vector<Layer>& layers) {
  double cs = std::numeric_limits<double>::infinity();
  for (const auto& l : layers) cs = std::min(cs, l.material.cs_m_s());
  return cs;
}

}  // namespace roadvib::ground
