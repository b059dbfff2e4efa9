// The mesh's element topology against the generated kernels: node counts, the node-order map onto the
// kernels' reference elements, outward local faces and mid-edge nodes on that reference, and volumes and
// Jacobian ratios of VTK-ordered elements (VTK file-format document, "Linear/Quadratic cells").
#include <gtest/gtest.h>

#include <set>

#include "roadvib/mesh/element.hpp"
#include "roadvib/mesh/kernels.hpp"
#include "roadvib/mesh/mesh_quality.hpp"

using namespace roadvib::mesh;

namespace {

const ElementType kTypes[] = {ElementType::tet4, ElementType::tet10, ElementType::wedge6, ElementType::wedge15,
                              ElementType::hex8};

/// Reference coordinates of the element's nodes in the mesh's numbering: mesh node kernel_node(t, a) sits at
/// the kernel's reference node a.
std::vector<Vec3> mesh_order_reference(ElementType t) {
  const auto& k = kernel_of(t);
  std::vector<Vec3> ref(static_cast<std::size_t>(k.n_nodes));
  for (int a = 0; a < k.n_nodes; ++a)
    for (int j = 0; j < 3; ++j) ref[static_cast<std::size_t>(kernel_node(t, a))][static_cast<std::size_t>(j)] = k.nodes_xi[3 * a + j];
  return ref;
}

Vec3 midpoint(const Vec3& p, const Vec3& q) { return {0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])}; }

/// One element of type t with the VTK node positions of a unit element: tet (0,0,0) (1,0,0) (0,1,0) (0,0,1);
/// wedge with triangle (0,0,0) (0,1,0) (1,0,0) facing away from its copy at z = 1 (vtkWedge.h); unit cube;
/// quadratic ones with their mid-edge nodes (local_edges order) at the middle of the edges.
GroundMesh unit_element(ElementType t) {
  GroundMesh m;
  switch (t) {
    case ElementType::tet4:
    case ElementType::tet10: m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; break;
    case ElementType::wedge6:
    case ElementType::wedge15: m.nodes = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}}; break;
    case ElementType::hex8:
      m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
      break;
  }
  if (t == ElementType::tet10 || t == ElementType::wedge15)
    for (const auto& ed : local_edges(t))
      m.nodes.push_back(midpoint(m.nodes[static_cast<std::size_t>(ed[0])], m.nodes[static_cast<std::size_t>(ed[1])]));
  ElementBlock* blocks[] = {&m.tet4, &m.tet10, &m.wedge6, &m.wedge15, &m.hex8};  // GroundMesh::blocks() order
  ElementBlock& b = *blocks[static_cast<int>(t)];
  for (std::size_t i = 0; i < m.nodes.size(); ++i) b.connectivity.push_back(i);
  b.region.push_back(0);
  b.part.push_back(Part::interior);
  return m;
}

}  // namespace

TEST(MesherElements, KernelsMatchTheElementTypes) {
  for (ElementType t : kTypes) {
    const auto& k = kernel_of(t);
    SCOPED_TRACE(element_type_name(t));
    EXPECT_EQ(k.n_nodes, nodes_per_element(t));
    EXPECT_EQ(k.dim, 3);
    EXPECT_EQ(std::string(k.name), element_type_name(t));
    std::set<int> image;
    for (int a = 0; a < k.n_nodes; ++a) image.insert(kernel_node(t, a));
    EXPECT_EQ(static_cast<int>(image.size()), k.n_nodes);  // a permutation
    EXPECT_EQ(*image.begin(), 0);
    EXPECT_EQ(*image.rbegin(), k.n_nodes - 1);
  }
  for (int n : {3, 4, 6, 8}) {
    EXPECT_EQ(face_kernel_of(n).n_nodes, n);
    EXPECT_EQ(face_kernel_of(n).dim, 2);
  }
}

TEST(MesherElements, LocalFacesPointOutwardOnTheKernelsReference) {
  for (ElementType t : kTypes) {
    SCOPED_TRACE(element_type_name(t));
    const auto ref = mesh_order_reference(t);
    const double* c = kernel_of(t).centre;
    for (const auto& f : local_faces(t)) {
      const Vec3 &a = ref[static_cast<std::size_t>(f.node[0])], &b = ref[static_cast<std::size_t>(f.node[1])],
                 &d = ref[static_cast<std::size_t>(f.node[2])];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
      const double nrm[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
      EXPECT_GT(nrm[0] * (a[0] - c[0]) + nrm[1] * (a[1] - c[1]) + nrm[2] * (a[2] - c[2]), 0);
      // The face's mid-edge nodes sit at the middle of consecutive corners (the face kernels' order).
      const int corners = f.n == 6 ? 3 : f.n == 8 ? 4 : f.n;
      for (int k = corners; k < f.n; ++k) {
        const auto& p = ref[static_cast<std::size_t>(f.node[static_cast<std::size_t>(k)])];
        const auto m = midpoint(ref[static_cast<std::size_t>(f.node[static_cast<std::size_t>(k - corners)])],
                                ref[static_cast<std::size_t>(f.node[static_cast<std::size_t>((k - corners + 1) % corners)])]);
        for (std::size_t j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(p[j], m[j]);
      }
    }
  }
}

TEST(MesherElements, MidEdgeNodesSitOnTheirLocalEdges) {
  for (ElementType t : {ElementType::tet10, ElementType::wedge15}) {
    SCOPED_TRACE(element_type_name(t));
    const auto ref = mesh_order_reference(t);
    const auto& edges = local_edges(t);
    ASSERT_EQ(static_cast<int>(edges.size()) + corner_count(t), nodes_per_element(t));
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const auto m = midpoint(ref[static_cast<std::size_t>(edges[k][0])], ref[static_cast<std::size_t>(edges[k][1])]);
      for (std::size_t j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(ref[static_cast<std::size_t>(corner_count(t)) + k][j], m[j]) << "edge " << k;
    }
  }
}

TEST(MesherElements, VtkOrderedElementsHavePositiveKernelVolumes) {
  for (ElementType t : kTypes) {
    SCOPED_TRACE(element_type_name(t));
    const GroundMesh m = unit_element(t);
    const ElementBlock& b = *m.blocks()[static_cast<std::size_t>(t)];
    const double exact = t == ElementType::hex8 ? 1.0 : (t == ElementType::wedge6 || t == ElementType::wedge15) ? 0.5 : 1.0 / 6.0;
    EXPECT_NEAR(element_volume(m, b, 0), exact, 1e-15);
    EXPECT_DOUBLE_EQ(element_jacobian_ratio(m, b, 0), 1.0);  // affine
  }
}
