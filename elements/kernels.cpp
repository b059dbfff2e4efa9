// elements/kernels.cpp — the symbolic definitions of the finite elements of the ground step; compiled against
// roadvib_codegen into gen_element_kernels, which writes the kernels of runtime/include/roadvib/fem/element_kernel.hpp.
// Shape functions: Zienkiewicz, Taylor & Zhu, "The Finite Element Method: Its Basis and Fundamentals",
// 7th ed. 2013, sections 6.5-6.8 (Lagrange tetrahedra in volume coordinates, serendipity quadrilaterals,
// trilinear hexahedra, triangular prisms); node orders from the VTK file-format document.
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
               {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, barycentric(3), true};
  return e;
}

ElementDef tet10() {
  ElementDef e{"tet10", "10-node quadratic tetrahedron (Abaqus C3D10)", Family::tetrahedron, 2,
               {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {}, false};
  return quadratic_simplex(e, 3, {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}});
}

ElementDef tri3() {
  return {"tri3", "3-node linear triangle (face of tet4 and wedge6)", Family::triangle, 1,
          {{0, 0}, {1, 0}, {0, 1}}, barycentric(2), true};
}

ElementDef tri6() {
  ElementDef e{"tri6", "6-node quadratic triangle (face of tet10 and wedge15)", Family::triangle, 2,
               {{0, 0}, {1, 0}, {0, 1}}, {}, false};
  return quadratic_simplex(e, 2, {{0, 1}, {1, 2}, {2, 0}});
}

const std::vector<std::vector<ex>> kSquare{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

ElementDef quad4() {
  ElementDef e{"quad4", "4-node bilinear quadrilateral (face of hex8 and wedge6)", Family::quadrilateral, 1, kSquare, {}, true};
  for (const auto& p : kSquare) e.N.push_back((1 + p[0] * xi(0)) * (1 + p[1] * xi(1)) / 4);
  return e;
}

// Serendipity: corners (1 + xi xa)(1 + eta ea)(xi xa + eta ea - 1)/4, mid-sides (1 - xi^2)(1 + eta ea)/2
// and (1 + xi xa)(1 - eta^2)/2 (ZTZ eq. 6.12).
ElementDef quad8() {
  ElementDef e{"quad8", "8-node serendipity quadrilateral (face of wedge15)", Family::quadrilateral, 2, kSquare, {}, false};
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
  ElementDef e{"hex8", "8-node trilinear hexahedron, full 2x2x2 integration (Abaqus C3D8)", Family::hexahedron, 1, {}, {}, true};
  for (int z : {-1, 1})
    for (const auto& p : kSquare) {
      e.nodes.push_back({p[0], p[1], z});
      e.N.push_back((1 + p[0] * xi(0)) * (1 + p[1] * xi(1)) * (1 + z * xi(2)) / 8);
    }
  return e;
}

// Prisms: triangle (xi, eta) x zeta in [-1, 1], corners 0-2 at zeta = -1.
ElementDef wedge6() {
  ElementDef e{"wedge6", "6-node linear prism (Abaqus C3D6), the shell of the ground mesh", Family::wedge, 1, {}, {}, true};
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
  ElementDef e{"wedge15", "15-node quadratic prism (Abaqus C3D15)", Family::wedge, 2, {}, {}, false};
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

}  // namespace

int main(int argc, char** argv) {
  return roadvib::codegen::elements::generate_main(
      argc, argv, {tet4(), tet10(), wedge6(), wedge15(), hex8(), tri3(), tri6(), quad4(), quad8()});
}
