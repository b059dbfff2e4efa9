// The small two-layer ground model of the sem_ground tests (soil Cs 130 m/s over a Cs 250 m/s half-space,
// optionally the asphalt and base of the validation case's road on a 3 m strip, 1 m elements); each test sets
// its own extents.
#pragma once

#include "roadvib/sem/ground_model.hpp"

namespace roadvib::test {

inline sem::GroundModelSpec small_ground_spec(bool road, double road_axis_y_m) {
  sem::GroundModelSpec s;
  s.soil = {{1.5, fem::Material::from_speeds("soil_layer_1", 130, 260, 1800, 0, "s1")},
            {0, fem::Material::from_speeds("soil_halfspace", 250, 500, 1900, 0, "s2")}};
  if (road)
    s.road = {{0.15, fem::Material::from_moduli("road_asphalt", 5e9, 0.35, 2300, 0, "a")},
              {0.30, fem::Material::from_moduli("road_base", 3e8, 0.35, 2100, 0, "b")}};
  s.road_width_m = 3.0, s.road_axis_y_m = road_axis_y_m;
  s.size_m = 1.0;
  return s;
}

}  // namespace roadvib::test
