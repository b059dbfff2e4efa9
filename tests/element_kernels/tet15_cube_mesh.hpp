// A small mesh of the mass-lumped P2+ tetrahedron (tet15) for the element tests: the cube [0, L]^3 cut into
// n^3 cubes, each into the six tetrahedra of Kuhn's (Freudenthal's) triangulation along its main diagonal,
// which is conforming across the cubes; mid-edge, face-centroid and centroid nodes shared through maps of
// their corners. Assembled (Eigen sparse) from the generated stiffness and nodal mass.
#pragma once

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <map>
#include <vector>

#include "roadvib/fem/element_kernel.hpp"

namespace roadvib::fem::test {

struct Tet15Mesh {
  std::vector<std::array<double, 3>> nodes;
  std::vector<std::array<int, 15>> elements;
  std::vector<bool> boundary;  ///< node on the cube's surface
  double L = 1;
};

/// The cube [0, L]^3, n cubes per side; `jitter` moves the interior vertices by up to jitter * h (the
/// elements stay straight-sided: the other nodes are placed at the midpoints and centroids of the corners).
inline Tet15Mesh tet15_cube(int n, double L, double jitter = 0) {
  Tet15Mesh m;
  m.L = L;
  const double h = L / n;
  auto vid = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        std::array<double, 3> p{i * h, j * h, k * h};
        const bool inner = i > 0 && i < n && j > 0 && j < n && k > 0 && k < n;
        if (inner && jitter > 0) {  // a fixed pseudo-random offset per vertex
          const unsigned s = unsigned(vid(i, j, k)) * 2654435761u;
          for (int d = 0; d < 3; ++d) p[d] += jitter * h * (double((s >> (8 * d)) & 255u) / 127.5 - 1.0);
        }
        m.nodes.push_back(p);
        m.boundary.push_back(!inner);
      }
  std::map<std::vector<int>, int> shared;  // sorted corner ids -> node
  auto node_of = [&](std::vector<int> corners) {
    std::sort(corners.begin(), corners.end());
    auto it = shared.find(corners);
    if (it != shared.end()) return it->second;
    std::array<double, 3> p{0, 0, 0};
    bool on_boundary = true;
    for (int c : corners) {
      for (int d = 0; d < 3; ++d) p[d] += m.nodes[std::size_t(c)][d] / double(corners.size());
      on_boundary = on_boundary && m.boundary[std::size_t(c)];
    }
    // On the surface only when all corners lie on one face of the cube.
    if (on_boundary) {
      bool same_face = false;
      for (int d = 0; d < 3; ++d)
        for (double side : {0.0, L}) {
          bool all = true;
          for (int c : corners) all = all && std::abs(m.nodes[std::size_t(c)][d] - side) < 1e-12 * L;
          same_face = same_face || all;
        }
      on_boundary = same_face;
    }
    const int id = int(m.nodes.size());
    m.nodes.push_back(p);
    m.boundary.push_back(on_boundary);
    shared[corners] = id;
    return id;
  };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const int edges[6][2] = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};
  const int faces[4][3] = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {0, 2, 1}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c{i, j, k};
          std::array<int, 4> v{};
          v[0] = vid(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[std::size_t(p[s])];
            v[std::size_t(s + 1)] = vid(c[0], c[1], c[2]);
          }
          // Positive orientation (det J > 0 in the VTK order).
          auto at = [&](int a) { return m.nodes[std::size_t(v[std::size_t(a)])]; };
          double e[3][3];
          for (int a = 0; a < 3; ++a)
            for (int d = 0; d < 3; ++d) e[a][d] = at(a + 1)[d] - at(0)[d];
          const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                             e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                             e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
          if (det < 0) std::swap(v[1], v[2]);
          std::array<int, 15> el{};
          for (int a = 0; a < 4; ++a) el[std::size_t(a)] = v[std::size_t(a)];
          for (int q = 0; q < 6; ++q) el[std::size_t(4 + q)] = node_of({v[std::size_t(edges[q][0])], v[std::size_t(edges[q][1])]});
          for (int f = 0; f < 4; ++f)
            el[std::size_t(10 + f)] = node_of({v[std::size_t(faces[f][0])], v[std::size_t(faces[f][1])], v[std::size_t(faces[f][2])]});
          el[14] = node_of({v[0], v[1], v[2], v[3]});
          m.elements.push_back(el);
        }
  return m;
}

/// The global stiffness (3 DOFs per node) and the nodal lumped mass (one value per DOF) of the mesh.
inline void assemble_tet15(const Tet15Mesh& m, double lambda, double mu, double rho, Eigen::SparseMatrix<double>& K,
                           Eigen::VectorXd& M) {
  const ElementKernel& k = element_kernel(Shape::tet15);
  const auto ndof = Eigen::Index(3 * m.nodes.size());
  std::vector<Eigen::Triplet<double>> t;
  M = Eigen::VectorXd::Zero(ndof);
  std::vector<double> X(45), Ke(45 * 45), ml(15);
  for (const auto& el : m.elements) {
    for (int a = 0; a < 15; ++a)
      for (int d = 0; d < 3; ++d) X[std::size_t(3 * a + d)] = m.nodes[std::size_t(el[std::size_t(a)])][std::size_t(d)];
    k.stiffness(X.data(), lambda, mu, Ke.data());
    k.mass_nodal(X.data(), rho, ml.data());
    for (int a = 0; a < 15; ++a)
      for (int i = 0; i < 3; ++i) {
        M[3 * el[std::size_t(a)] + i] += ml[std::size_t(a)];
        for (int b = 0; b < 15; ++b)
          for (int j = 0; j < 3; ++j)
            t.emplace_back(3 * el[std::size_t(a)] + i, 3 * el[std::size_t(b)] + j, Ke[std::size_t((3 * a + i) * 45 + 3 * b + j)]);
      }
  }
  K.resize(ndof, ndof);
  K.setFromTriplets(t.begin(), t.end());
}

}  // namespace roadvib::fem::test
