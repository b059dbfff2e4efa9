// The generated finite element kernels (roadvib_element_kernels, runtime/include/roadvib/fem/element_kernel.hpp)
// of the mesh's element and face types, and an element's nodes in the order of the kernel's reference
// element. The kernels hold the reference elements, shape functions, quadrature, det J and volumes; the
// mesher keeps only the topology (element.hpp) and this node-order map.
#pragma once

#include <cstddef>

#include "roadvib/fem/element_kernel.hpp"
#include "roadvib/mesh/ground_mesh.hpp"

namespace roadvib::mesh {

/// Largest node count of a mesh element (wedge15).
inline constexpr int kMaxElementNodes = 15;

fem::Shape kernel_shape(ElementType t);
/// The face shape with n_nodes nodes: 3 tri3, 6 tri6, 4 quad4, 8 quad8.
fem::Shape face_kernel_shape(int n_nodes);
const fem::ElementKernel& kernel_of(ElementType t);
/// Face nodes (FaceRef order: corners counter-clockwise seen from outside, then mid-edges 01 12 20 or
/// 01 12 23 30) are already in the face kernels' order.
const fem::ElementKernel& face_kernel_of(int n_nodes);

/// The mesh node of kernel node a: a for tetrahedra and hexahedra. Wedges: the mesh has VTK wedges, whose
/// triangle 0,1,2 has its right-hand normal pointing away from 3,4,5 (ground_mesh.hpp), while the kernels'
/// reference wedge has it pointing towards them; swapping corners 1 <-> 2 and 4 <-> 5 maps one onto the
/// other, and the wedge15 mid-edge nodes follow (kernel edges 01 12 20 | 34 45 53 | 03 14 25 are mesh edges
/// 20 12 01 | 53 45 34 | 03 25 14). With it every valid element has a positive kernel volume.
int kernel_node(ElementType t, int a);
/// out[a] = nodes[kernel_node(t, a)] for the element's nodes.
void kernel_nodes(ElementType t, const std::size_t* nodes, std::size_t* out);
/// Nodal coordinates X[3a + i] of the element with these (mesh-order) nodes, in kernel order.
void kernel_coordinates(const GroundMesh& m, ElementType t, const std::size_t* nodes, double* X);

}  // namespace roadvib::mesh
