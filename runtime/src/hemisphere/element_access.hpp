// Internal helpers of roadvib_hemisphere: the generated kernel of a mesh element or face, the element's nodes
// in the kernel's order, and the gathering of its nodal coordinates into the kernels' layout X[3a + i].
#pragma once

#include <array>
#include <stdexcept>

#include "roadvib/fem/element_kernel.hpp"
#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::hemisphere::detail {

inline fem::Shape volume_shape(mesh::ElementType t) {
  switch (t) {
    case mesh::ElementType::tet4: return fem::Shape::tet4;
    case mesh::ElementType::tet10: return fem::Shape::tet10;
    case mesh::ElementType::wedge6: return fem::Shape::wedge6;
    case mesh::ElementType::wedge15: return fem::Shape::wedge15;
    case mesh::ElementType::hex8: return fem::Shape::hex8;
  }
  throw std::logic_error("unknown element type");
}

inline fem::Shape face_shape(int n_nodes) {
  switch (n_nodes) {
    case 3: return fem::Shape::tri3;
    case 6: return fem::Shape::tri6;
    case 4: return fem::Shape::quad4;
    case 8: return fem::Shape::quad8;
  }
  throw std::logic_error("face with an unsupported number of nodes");
}

/// The element's nodes in the order of the kernel's reference element (element_kernel.hpp). Tetrahedra and
/// hexahedra: the mesher's order. Wedges: the mesher writes VTK wedges, whose triangle 0,1,2 has its
/// right-hand normal pointing away from 3,4,5 (ground_mesh.hpp), while the kernels' reference wedge has it
/// pointing towards them (det J > 0). Swapping corners 1 <-> 2 and 4 <-> 5 maps one onto the other; the
/// wedge15 mid-edge nodes follow (kernel edges 01 12 20 | 34 45 53 | 03 14 25 are mesher edges
/// 20 12 01 | 53 45 34 | 03 25 14). With it every valid element has a positive kernel volume.
inline void kernel_nodes(mesh::ElementType t, const std::size_t* nodes, std::size_t* out) {
  static constexpr std::array<int, 6> kWedge6{0, 2, 1, 3, 5, 4};
  static constexpr std::array<int, 15> kWedge15{0, 2, 1, 3, 5, 4, 8, 7, 6, 11, 10, 9, 12, 14, 13};
  const int n = mesh::nodes_per_element(t);
  for (int a = 0; a < n; ++a) {
    const int src = t == mesh::ElementType::wedge6    ? kWedge6[static_cast<std::size_t>(a)]
                    : t == mesh::ElementType::wedge15 ? kWedge15[static_cast<std::size_t>(a)]
                                                      : a;
    out[a] = nodes[src];
  }
}

inline void gather(const mesh::GroundMesh& m, const std::size_t* nodes, int n, double* X) {
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < 3; ++i) X[3 * a + i] = m.nodes[nodes[a]][static_cast<std::size_t>(i)];
}

inline const mesh::ElementBlock& block_of(const mesh::GroundMesh& m, mesh::ElementType t) {
  return *m.blocks()[static_cast<std::size_t>(t)];
}

}  // namespace roadvib::hemisphere::detail
