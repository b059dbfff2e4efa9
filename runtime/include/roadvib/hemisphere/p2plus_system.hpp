// The ground step's system on the mass-lumped P2+ elements (Geevers, Mulder and van der Vegt, SIAM J. Sci.
// Comput. 40(5), A2830, 2018): the mesher's quadratic hemisphere (tet10 interior, wedge15 shell) enriched
// into tet15 and wedge21 (fem/element_kernel.hpp) by new nodes appended after the mesh's own, at the
// reference positions of the enriched elements mapped by the quadratic ones (so the geometry is the mesh's):
// a centroid per triangular face (shared by its two elements), a centre per quadrilateral face of the
// shell, a centroid per element. K (generated stiffness), C = sum_r beta_r K_r + the ring's Lysmer-
// Kuhlemeyer dashpots (tri7, consistent) and the diagonal mass of the nodal quadrature, positive, with the
// optimal convergence of the consistent mass. For explicit central difference without a mass solve.
#pragma once

#include "roadvib/hemisphere/assembly.hpp"

namespace roadvib::hemisphere {

struct P2PlusSystem {
  GroundSystem system;             ///< K, C, M_lumped (M is left empty) on every node, mesh nodes first
  std::vector<mesh::Vec3> nodes;   ///< every node's coordinates [m], the mesh's first
  std::size_t n_mesh_nodes = 0;    ///< the mesh's nodes: ids 0 .. n_mesh_nodes - 1 keep their numbers
  std::size_t n_added_nodes = 0;   ///< face, quadrilateral and element centroids
  std::size_t n_elements = 0;
};

/// Enriches and assembles. InputError("--order") unless the mesh is quadratic (tet10 and wedge15 only, no
/// road, no ties); InputError("material ...") for a missing material.
P2PlusSystem assemble_p2plus_system(const mesh::GroundMesh& mesh, const RegionMaterials& mats, bool ring_dashpots);

}  // namespace roadvib::hemisphere
