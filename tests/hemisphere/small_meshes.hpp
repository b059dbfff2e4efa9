// Small ground meshes for the ground-step tests (R = 8 m, coarse), as in
// tests/mesher: the mixed model (tetrahedra, prism shell, road hexahedra tied on top) of order 1 or 2.
#pragma once

#include "roadvib/fem/material.hpp"
#include "roadvib/hemisphere/assembly.hpp"
#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::hemisphere::test {

inline mesh::GroundMeshSpec small_spec(int order, bool road) {
  mesh::GroundMeshSpec s;
  s.radius_m = 8;
  s.road_length_m = 6;
  s.receiver_max_distance_m = 6;
  s.interior_size_m = order == 1 ? 0.9 : 1.6;  // quadratic elements: coarser, for the test's run time
  s.refined_size_m = order == 1 ? 0.6 : 1.0;
  s.road_size_m = 0.5;
  s.refined_depth_m = 0.8;
  s.facet_distance_m = 0.01;
  s.order = order;
  s.road = road;
  return s;
}

/// A different material in every region (so that per-region assembly is exercised).
inline RegionMaterials varied_materials(const mesh::GroundMesh& m, double beta_s = 0) {
  RegionMaterials mats;
  for (std::size_t i = 0; i < m.region_names.size(); ++i) {
    const double k = static_cast<double>(i);
    mats[m.region_names[i]] = fem::Material::from_speeds(m.region_names[i], 120 + 30 * k, 260 + 70 * k, 1800 + 50 * k,
                                                         beta_s, m.region_names[i]);
  }
  return mats;
}

inline RegionMaterials uniform_materials(const mesh::GroundMesh& m, const fem::Material& mat) {
  RegionMaterials mats;
  for (const auto& n : m.region_names) mats[n] = mat;
  return mats;
}

}  // namespace roadvib::hemisphere::test
