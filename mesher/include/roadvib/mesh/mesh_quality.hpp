// Measures of a GroundMesh: element volumes, dihedral angles, edge lengths, per region; used by the
// report, the VTU cell data and the tests.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::mesh {

/// Signed volume of element e of block b: the generated kernel's sum_q w_q det J_q over its mass rule
/// (exact for these elements, curved ones too: det J is a polynomial within that rule's degree).
double element_volume(const GroundMesh& m, const ElementBlock& b, std::size_t e);

/// Minimum dihedral angle [deg]: a tet's six dihedral angles; for wedges and hexes, the dihedral
/// angles of the corner tetrahedra along their corner edges (an angle-based quality measure).
double element_min_dihedral_deg(const GroundMesh& m, const ElementBlock& b, std::size_t e);

/// Smallest det J over the points of the kernel's mass rule divided by the largest |det J|
/// (1 = affine; <= 0 inverted).
double element_jacobian_ratio(const GroundMesh& m, const ElementBlock& b, std::size_t e);

struct MeshStats {
  std::map<std::string, double> volume_m3;        ///< by region name, plus "total"
  std::map<std::string, double> median_edge_m;    ///< by region name
  std::map<std::string, double> max_edge_m;       ///< by region name
  double min_dihedral_deg = 0;                    ///< over the interior tetrahedra
  double min_dihedral_shell_deg = 0;              ///< over the shell prisms (corner measure)
  double min_dihedral_road_deg = 0;               ///< over the road hexahedra (corner measure)
  double min_volume_m3 = 0;                       ///< smallest element volume
  double free_surface_area_m2 = 0;                ///< soil surface outside the road + shell top + soil under road
  /// Per refined region: fraction of the tetrahedron edges with both ends in the box that are at most
  /// 1.2 x its target size (the mesher tests require at least 0.95).
  std::map<std::string, double> refined_edge_fraction;
};

MeshStats mesh_stats(const GroundMesh& m);

/// Edge lengths of the elements of one region (unique corner edges) [m].
std::vector<double> region_edges_m(const GroundMesh& m, int region);

/// Area of a face [m^2] (flat corner polygon: triangles, or quads split into two triangles).
double face_area_m2(const GroundMesh& m, const FaceRef& f);

}  // namespace roadvib::mesh
