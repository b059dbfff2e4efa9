// elements/kernels.cpp — the symbolic definitions of the finite elements of the ground step; compiled against
// roadvib_codegen into gen_element_kernels, which writes the kernels of runtime/include/roadvib/fem/element_kernel.hpp.
// Shape functions: Zienkiewicz, Taylor & Zhu, "The Finite Element Method: Its Basis and Fundamentals",
// 7th ed. 2013, sections 6.5-6.8 (Lagrange tetrahedra in volume coordinates, serendipity quadrilaterals,
// trilinear hexahedra, triangular prisms); node orders from the VTK file-format document. The mass-lumped
// P2+ simplices (tri7, tet15): P2 enriched with the face and interior bubbles and lumped by the nodal
// quadrature of Chin-Joe-Kong, Mulder & van Veldhuizen (J. Eng. Math. 35, 405, 1999), the P2+ elements of
// Geevers, Mulder & van der Vegt (SIAM J. Sci. Comput. 40(5), A2830, 2018).
#include <ginac/ginac.h>

#include "roadvib/codegen/elements/element_def.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using roadvib::codegen::elements::ElementDef;
using roadvib::codegen::elements::Family;
using roadvib::codegen::elements::xi;

// Linear simplex: barycentric L0 = 1 - sum xi, L_k = xi_{k-1}.
std::vector<ex> barycentric(int dim) {
  ex l0 = 1;
  for (int k = 0; k < dim; ++k) l0 -= xi(k);
  std::vector<ex> L{l0};
  for (int k = 0; k < dim; ++k) L.push_back(xi(k));
  return L;
}

// Quadratic simplex: corners L (2L - 1), mid-edge 4 Li Lj (ZTZ eq. 6.30), node at the edge midpoint.
ElementDef quadratic_simplex(ElementDef e, int dim, const std::vector<std::pair<int, int>>& edges) {
  const auto L = barycentric(dim);
  for (int a = 0; a <= dim; ++a) e.N.push_back(L[a] * (2 * L[a] - 1));
  const auto corners = e.nodes;
  for (auto [i, j] : edges) {
    e.N.push_back(4 * L[i] * L[j]);
    std::vector<ex> p;
    for (int k = 0; k < dim; ++k) p.push_back((corners[i][k] + corners[j][k]) / 2);
    e.nodes.push_back(p);
  }
  return e;
}

ElementDef tet4() {
  ElementDef e{"tet4", "4-node linear tetrahedron (Abaqus C3D4)", Family::tetrahedron, 1,
               {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, barycentric(3), true, {}};
  return e;
}

ElementDef tet10() {
  ElementDef e{"tet10", "10-node quadratic tetrahedron (Abaqus C3D10)", Family::tetrahedron, 2,
               {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {}, false, {}};
  return quadratic_simplex(e, 3, {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}});
}

ElementDef tri3() {
  return {"tri3", "3-node linear triangle (face of tet4 and wedge6)", Family::triangle, 1,
          {{0, 0}, {1, 0}, {0, 1}}, barycentric(2), true, {}};
}

ElementDef tri6() {
  ElementDef e{"tri6", "6-node quadratic triangle (face of tet10 and wedge15)", Family::triangle, 2,
               {{0, 0}, {1, 0}, {0, 1}}, {}, false, {}};
  return quadratic_simplex(e, 2, {{0, 1}, {1, 2}, {2, 0}});
}

const std::vector<std::vector<ex>> kSquare{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

ElementDef quad4() {
  ElementDef e{"quad4", "4-node bilinear quadrilateral (face of hex8 and wedge6)", Family::quadrilateral, 1, kSquare, {}, true, {}};
  for (const auto& p : kSquare) e.N.push_back((1 + p[0] * xi(0)) * (1 + p[1] * xi(1)) / 4);
  return e;
}

// Serendipity: corners (1 + xi xa)(1 + eta ea)(xi xa + eta ea - 1)/4, mid-sides (1 - xi^2)(1 + eta ea)/2
// and (1 + xi xa)(1 - eta^2)/2 (ZTZ eq. 6.12).
ElementDef quad8() {
  ElementDef e{"quad8", "8-node serendipity quadrilateral (face of wedge15)", Family::quadrilateral, 2, kSquare, {}, false, {}};
  for (const auto& p : kSquare)
    e.N.push_back((1 + p[0] * xi(0)) * (1 + p[1] * xi(1)) * (p[0] * xi(0) + p[1] * xi(1) - 1) / 4);
  for (int k = 0; k < 4; ++k) {
    const auto &p = kSquare[k], &q = kSquare[(k + 1) % 4];
    const std::vector<ex> m{(p[0] + q[0]) / 2, (p[1] + q[1]) / 2};
    e.nodes.push_back(m);
    e.N.push_back(m[0].is_zero() ? (1 - xi(0) * xi(0)) * (1 + m[1] * xi(1)) / 2
                                 : (1 + m[0] * xi(0)) * (1 - xi(1) * xi(1)) / 2);
  }
  return e;
}

ElementDef hex8() {
  ElementDef e{"hex8", "8-node trilinear hexahedron, full 2x2x2 integration (Abaqus C3D8)", Family::hexahedron, 1, {}, {}, true, {}};
  for (int z : {-1, 1})
    for (const auto& p : kSquare) {
      e.nodes.push_back({p[0], p[1], z});
      e.N.push_back((1 + p[0] * xi(0)) * (1 + p[1] * xi(1)) * (1 + z * xi(2)) / 8);
    }
  return e;
}

// Prisms: triangle (xi, eta) x zeta in [-1, 1], corners 0-2 at zeta = -1.
ElementDef wedge6() {
  ElementDef e{"wedge6", "6-node linear prism (Abaqus C3D6), the shell of the ground mesh", Family::wedge, 1, {}, {}, true, {}};
  const auto L = barycentric(2);
  const std::vector<std::vector<ex>> tri{{0, 0}, {1, 0}, {0, 1}};
  for (int z : {-1, 1})
    for (int a = 0; a < 3; ++a) {
      e.nodes.push_back({tri[a][0], tri[a][1], z});
      e.N.push_back(L[a] * (1 + z * xi(2)) / 2);
    }
  return e;
}

// 15-node serendipity prism (ZTZ section 6.8, fig. 6.19): corners L (2L - 1)(1 + z zeta)/2 - L (1 - zeta^2)/2,
// triangle mid-edges 2 Li Lj (1 + z zeta), vertical mid-edges L (1 - zeta^2).
ElementDef wedge15() {
  ElementDef e{"wedge15", "15-node quadratic prism (Abaqus C3D15)", Family::wedge, 2, {}, {}, false, {}};
  const auto L = barycentric(2);
  const std::vector<std::vector<ex>> tri{{0, 0}, {1, 0}, {0, 1}};
  const ex z2 = 1 - xi(2) * xi(2);
  for (int z : {-1, 1})
    for (int a = 0; a < 3; ++a) {
      e.nodes.push_back({tri[a][0], tri[a][1], z});
      e.N.push_back(L[a] * (2 * L[a] - 1) * (1 + z * xi(2)) / 2 - L[a] * z2 / 2);
    }
  for (int z : {-1, 1})
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3;
      e.nodes.push_back({(tri[a][0] + tri[b][0]) / 2, (tri[a][1] + tri[b][1]) / 2, z});
      e.N.push_back(2 * L[a] * L[b] * (1 + z * xi(2)));
    }
  for (int a = 0; a < 3; ++a) {
    e.nodes.push_back({tri[a][0], tri[a][1], 0});
    e.N.push_back(L[a] * z2);
  }
  return e;
}

// The 7-node P2+ triangle: the bubble b = 27 L0 L1 L2 (1 at the centroid, 0 at the other nodes); each
// P2 function minus its centroid value times b: mid-edges 4 Li Lj - 4/9 b, corners Li (2 Li - 1) + 1/9 b.
// Nodal weights (area 1/2): corners 1/40, mid-edges 1/15, centroid 9/40 (degree 3).
ElementDef tri7() {
  ElementDef e = tri6();
  e.name = "tri7", e.description = "7-node mass-lumped P2+ triangle (face of tet15)", e.lumped = false;
  const auto L = barycentric(2);
  const ex b = 27 * L[0] * L[1] * L[2];
  for (int a = 0; a < 6; ++a) e.N[a] = e.N[a] + (a < 3 ? numeric(1, 9) : numeric(-4, 9)) * b;
  e.N.push_back(b);
  e.nodes.push_back({numeric(1, 3), numeric(1, 3)});
  e.nodal_weights = {numeric(1, 40), numeric(1, 40), numeric(1, 40), numeric(1, 15), numeric(1, 15), numeric(1, 15),
                     numeric(9, 40)};
  return e;
}

// The 15-node P2+ tetrahedron: the interior bubble c = 256 L0 L1 L2 L3; the face bubbles 27 Li Lj Lk minus
// 27/64 c (zero at the centroid); then each P2 function minus its values at the face centroids times their
// bubbles and at the centroid times c: mid-edges 4 Li Lj - 4/9 (its two faces' bubbles) - 1/4 c, corners
// Li (2 Li - 1) + 1/9 (its three faces' bubbles) + 1/8 c. Nodal weights (volume 1/6; Chin-Joe-Kong et al.
// 1999): corners 17/5040, mid-edges 2/315, face centroids 9/560, centroid 16/315; exact for degree 3 and
// for the bubbles.
ElementDef tet15() {
  ElementDef e = tet10();
  e.name = "tet15", e.description = "15-node mass-lumped P2+ tetrahedron (Geevers, Mulder & van der Vegt 2018)";
  const auto L = barycentric(3);
  const ex c = 256 * L[0] * L[1] * L[2] * L[3];
  // The mesh's local faces 013, 123, 203, 021 (mesher/include/roadvib/mesh/element.hpp).
  const int faces[4][3] = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {0, 2, 1}};
  const std::vector<std::vector<ex>> corner{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<ex> face_bubble;
  for (const auto& f : faces) face_bubble.push_back(27 * L[f[0]] * L[f[1]] * L[f[2]] - numeric(27, 64) * c);
  auto on_face = [&](int face, int node) { return node == faces[face][0] || node == faces[face][1] || node == faces[face][2]; };
  const int edges[6][2] = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};
  for (int a = 0; a < 4; ++a) {
    ex n = e.N[a] + numeric(1, 8) * c;
    for (int f = 0; f < 4; ++f)
      if (on_face(f, a)) n += numeric(1, 9) * face_bubble[f];
    e.N[a] = n;
  }
  for (int k = 0; k < 6; ++k) {
    ex n = e.N[4 + k] - numeric(1, 4) * c;
    for (int f = 0; f < 4; ++f)
      if (on_face(f, edges[k][0]) && on_face(f, edges[k][1])) n -= numeric(4, 9) * face_bubble[f];
    e.N[4 + k] = n;
  }
  for (int f = 0; f < 4; ++f) {
    e.N.push_back(face_bubble[f]);
    std::vector<ex> p(3, 0);
    for (int v : faces[f])
      for (int k = 0; k < 3; ++k) p[k] += corner[v][k] / 3;
    e.nodes.push_back(p);
  }
  e.N.push_back(c);
  e.nodes.push_back({numeric(1, 4), numeric(1, 4), numeric(1, 4)});
  e.nodal_weights.assign(4, numeric(17, 5040));
  for (int k = 0; k < 6; ++k) e.nodal_weights.push_back(numeric(2, 315));
  for (int f = 0; f < 4; ++f) e.nodal_weights.push_back(numeric(9, 560));
  e.nodal_weights.push_back(numeric(16, 315));
  return e;
}

// The 21-node P2+ prism of the shell: tri7 in (xi, eta) times the 3-point Gauss-Lobatto-Legendre Lagrange
// basis in zeta (-1, 0, 1), so that its triangular faces are tet15's tri7 and its nodal rule is the product
// of tri7's and Lobatto's (1/3, 4/3, 1/3): exact for cubics in (xi, eta) times cubics in zeta. Nodes in
// VTK's 21-point Lagrange wedge order: wedge15's, the bottom and top centroids, the centres of the
// quadrilateral faces 0143, 1254, 2035, the centroid.
ElementDef wedge21() {
  ElementDef e{"wedge21", "21-node mass-lumped P2+ prism (tri7 x 3 Gauss-Lobatto-Legendre points)", Family::wedge, 2, {}, {}, false, {}};
  const ElementDef t = tri7();
  const ex z = xi(2);
  const ex G[3] = {z * (z - 1) / 2, 1 - z * z, z * (z + 1) / 2};  // at zeta = -1, 0, 1
  const ex Gz[3] = {-1, 0, 1};
  const ex Gw[3] = {numeric(1, 3), numeric(4, 3), numeric(1, 3)};
  // (triangle node, zeta level) per prism node.
  const int order[21][2] = {{0, 0}, {1, 0}, {2, 0}, {0, 2}, {1, 2}, {2, 2}, {3, 0}, {4, 0}, {5, 0}, {3, 2}, {4, 2},
                            {5, 2}, {0, 1}, {1, 1}, {2, 1}, {6, 0}, {6, 2}, {3, 1}, {4, 1}, {5, 1}, {6, 1}};
  for (const auto& [i, k] : order) {
    e.nodes.push_back({t.nodes[std::size_t(i)][0], t.nodes[std::size_t(i)][1], Gz[k]});
    e.N.push_back(t.N[std::size_t(i)] * G[k]);
    e.nodal_weights.push_back(t.nodal_weights[std::size_t(i)] * Gw[k]);
  }
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  return roadvib::codegen::elements::generate_main(
      argc, argv, {tet4(), tet10(), wedge6(), wedge15(), hex8(), tri3(), tri6(), quad4(), quad8(), tet15(), tri7(), wedge21()});
}
