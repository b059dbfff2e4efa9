// What the mesher will make and take, from the resolved inputs alone (before CGAL runs): the element and
// node counts from the size field (the interior's tetrahedra from the integral of 1 / h^3 over its volume,
// the shell's prisms from the integral of 1 / h^2 over the inner sphere, the road's hexahedra from its
// sizes), and from them the memory and the time of the meshing. The constants are measured ratios of the
// meshes this mesher builds (CGAL Mesh_3 with the size field and criteria of interior_cgal.cpp).
#pragma once

#include "roadvib/common/estimate.hpp"
#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::mesh {

struct MeshEstimate {
  double tetrahedra = 0, prisms = 0, hexahedra = 0;
  double nodes = 0;
  double elements() const { return tetrahedra + prisms + hexahedra; }
  /// The meshing's memory ("mesher", "base") and time ("meshing") parts.
  Estimate resources;
};

/// The estimate for a resolved spec (mesh::resolved): its order sets the nodes (tet10: the mid-edge nodes).
MeshEstimate estimate_mesh(const GroundMeshSpec& resolved_spec);

/// "about 1.2e+06 elements (1.1e+06 tetrahedra, 4.1e+04 prisms, 1.3e+04 hexahedra), 2.2e+05 nodes".
std::string format_mesh_counts(const MeshEstimate& e);

/// The option of the size that makes most of the elements: "--refined-size-m" when the default refined
/// regions hold most of them, "mesh.refined" for the case's own refined boxes, else "--interior-size-m".
std::string finest_size_option(const GroundMeshSpec& resolved_spec);

/// "a larger --interior-size-m (now 1 m) or --refined-size-m (now 0.3 m), or a smaller --radius-m (now 30 m)".
std::string coarser_mesh_advice(const GroundMeshSpec& resolved_spec);

/// InputError(option) when the meshing would not fit in the memory available (roadvib::require_memory),
/// naming the counts and `reduce`.
void require_mesh_fits(const MeshEstimate& e, const std::string& option, const std::string& reduce);

}  // namespace roadvib::mesh
