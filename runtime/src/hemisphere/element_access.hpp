// Internal helpers of roadvib_hemisphere: the gathering of nodal coordinates into the kernels' layout
// X[3a + i] and the block of an element type. The kernel of a mesh element or face and the element's nodes
// in the kernel's order are the mesher's (roadvib/mesh/kernels.hpp).
#pragma once

#include "roadvib/fem/element_kernel.hpp"
#include "roadvib/mesh/ground_mesh.hpp"
#include "roadvib/mesh/kernels.hpp"

namespace roadvib::hemisphere::detail {

inline void gather(const mesh::GroundMesh& m, const std::size_t* nodes, int n, double* X) {
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < 3; ++i) X[3 * a + i] = m.nodes[nodes[a]][static_cast<std::size_t>(i)];
}

inline const mesh::ElementBlock& block_of(const mesh::GroundMesh& m, mesh::ElementType t) {
  return *m.blocks()[static_cast<std::size_t>(t)];
}

}  // namespace roadvib::hemisphere::detail
