// The mesh element types' generated kernels and the node-order map onto their reference elements (kernels.hpp).
#include "roadvib/mesh/kernels.hpp"

#include <array>
#include <stdexcept>

namespace roadvib::mesh {

fem::Shape kernel_shape(ElementType t) {
  switch (t) {
    case ElementType::tet4: return fem::Shape::tet4;
    case ElementType::tet10: return fem::Shape::tet10;
    case ElementType::wedge6: return fem::Shape::wedge6;
    case ElementType::wedge15: return fem::Shape::wedge15;
    case ElementType::hex8: return fem::Shape::hex8;
  }
  throw std::logic_error("kernel_shape: unknown element type");
}

fem::Shape face_kernel_shape(int n_nodes) {
  switch (n_nodes) {
    case 3: return fem::Shape::tri3;
    case 6: return fem::Shape::tri6;
    case 4: return fem::Shape::quad4;
    case 8: return fem::Shape::quad8;
  }
  throw std::logic_error("face_kernel_shape: a face has 3, 4, 6 or 8 nodes");
}

const fem::ElementKernel& kernel_of(ElementType t) { return fem::element_kernel(kernel_shape(t)); }
const fem::ElementKernel& face_kernel_of(int n_nodes) { return fem::element_kernel(face_kernel_shape(n_nodes)); }

int kernel_node(ElementType t, int a) {
  static constexpr std::array<int, 6> kWedge6{0, 2, 1, 3, 5, 4};
  static constexpr std::array<int, 15> kWedge15{0, 2, 1, 3, 5, 4, 8, 7, 6, 11, 10, 9, 12, 14, 13};
  if (t == ElementType::wedge6) return kWedge6[static_cast<std::size_t>(a)];
  if (t == ElementType::wedge15) return kWedge15[static_cast<std::size_t>(a)];
  return a;
}

void kernel_nodes(ElementType t, const std::size_t* nodes, std::size_t* out) {
  const int n = nodes_per_element(t);
  for (int a = 0; a < n; ++a) out[a] = nodes[kernel_node(t, a)];
}

void kernel_coordinates(const GroundMesh& m, ElementType t, const std::size_t* nodes, double* X) {
  const int n = nodes_per_element(t);
  for (int a = 0; a < n; ++a)
    for (std::size_t i = 0; i < 3; ++i) X[3 * a + static_cast<int>(i)] = m.nodes[nodes[kernel_node(t, a)]][i];
}

}  // namespace roadvib::mesh
