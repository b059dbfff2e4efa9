// Small meshes of the mass-lumped P2+ elements for the element tests, on the cube [0, L]^3 cut into n^3
// cubes: tet15, each cube into the six tetrahedra of Kuhn's (Freudenthal's) triangulation along its main
// diagonal, which is conforming across the cubes; wedge21, each cube into two prisms over the diagonal of
// its base. Mid-edge, face-centre and centroid nodes are shared through maps of their corners and sit at
// the corners' mean (straight-sided elements). Assembled (Eigen sparse) from the generated stiffness and
// nodal mass.
#pragma once

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <map>
#include <vector>

#include "roadvib/fem/element_kernel.hpp"

namespace roadvib::fem::test {

struct LumpedMesh {
  Shape shape = Shape::tet15;
  std::vector<std::array<double, 3>> nodes;
  std::vector<std::vector<int>> elements;
  std::vector<bool> boundary;  ///< node on the cube's surface
  double L = 1;

  /// The node of the corners' mean, shared by every element that asks for the same corners.
  int node_of(std::vector<int> corners) {
    std::sort(corners.begin(), corners.end());
    auto it = shared_.find(corners);
    if (it != shared_.end()) return it->second;
    std::array<double, 3> p{0, 0, 0};
    for (int c : corners)
      for (int d = 0; d < 3; ++d) p[std::size_t(d)] += nodes[std::size_t(c)][std::size_t(d)] / double(corners.size());
    // On the surface when all corners lie on one face of the cube.
    bool on_boundary = false;
    for (int d = 0; d < 3; ++d)
      for (double side : {0.0, L}) {
        bool all = true;
        for (int c : corners) all = all && std::abs(nodes[std::size_t(c)][std::size_t(d)] - side) < 1e-12 * L;
        on_boundary = on_boundary || all;
      }
    const int id = int(nodes.size());
    nodes.push_back(p);
    boundary.push_back(on_boundary);
    shared_[corners] = id;
    return id;
  }

 private:
  std::map<std::vector<int>, int> shared_;
};

/// The (n + 1)^3 vertices of the cube's grid, i fastest; `offset(i, j, k)` moves a vertex.
template <class Offset>
void cube_vertices(LumpedMesh& m, int n, Offset offset) {
  const double h = m.L / n;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        std::array<double, 3> p{i * h, j * h, k * h};
        const auto o = offset(i, j, k);
        for (int d = 0; d < 3; ++d) p[std::size_t(d)] += o[std::size_t(d)];
        m.nodes.push_back(p);
        m.boundary.push_back(i == 0 || i == n || j == 0 || j == n || k == 0 || k == n);
      }
}

/// A fixed pseudo-random number in [-1, 1] of an integer seed and a channel.
inline double pseudo_random(unsigned seed, int channel) {
  const unsigned s = seed * 2654435761u;
  return double((s >> (8 * channel)) & 255u) / 127.5 - 1.0;
}

/// tet15 on the cube [0, L]^3, n cubes per side; `jitter` moves the interior vertices by up to jitter * h.
inline LumpedMesh tet15_cube(int n, double L, double jitter = 0) {
  LumpedMesh m;
  m.L = L, m.shape = Shape::tet15;
  const double h = L / n;
  auto vid = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  cube_vertices(m, n, [&](int i, int j, int k) {
    std::array<double, 3> o{0, 0, 0};
    if (i > 0 && i < n && j > 0 && j < n && k > 0 && k < n)
      for (int d = 0; d < 3; ++d) o[std::size_t(d)] = jitter * h * pseudo_random(unsigned(vid(i, j, k)), d);
    return o;
  });
  auto node_of = [&](std::vector<int> corners) { return m.node_of(std::move(corners)); };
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
          std::vector<int> el(15);
          for (int a = 0; a < 4; ++a) el[std::size_t(a)] = v[std::size_t(a)];
          for (int q = 0; q < 6; ++q) el[std::size_t(4 + q)] = node_of({v[std::size_t(edges[q][0])], v[std::size_t(edges[q][1])]});
          for (int f = 0; f < 4; ++f)
            el[std::size_t(10 + f)] = node_of({v[std::size_t(faces[f][0])], v[std::size_t(faces[f][1])], v[std::size_t(faces[f][2])]});
          el[14] = node_of({v[0], v[1], v[2], v[3]});
          m.elements.push_back(el);
        }
  return m;
}

/// wedge21 on the cube [0, L]^3: n x n base squares, each cut into two triangles (counter-clockwise seen
/// from +z), extruded through n layers. `jitter` moves the interior columns in x, y and the interior layers
/// in z by up to jitter * h, so that every prism stays a straight extrusion of a triangle (affine).
inline LumpedMesh wedge21_cube(int n, double L, double jitter = 0) {
  LumpedMesh m;
  m.L = L, m.shape = Shape::wedge21;
  const double h = L / n;
  auto vid = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  cube_vertices(m, n, [&](int i, int j, int k) {
    std::array<double, 3> o{0, 0, 0};
    if (i > 0 && i < n && j > 0 && j < n)
      for (int d = 0; d < 2; ++d) o[std::size_t(d)] = jitter * h * pseudo_random(unsigned(i + (n + 1) * j), d);
    if (k > 0 && k < n) o[2] = jitter * h * pseudo_random(unsigned(k), 2);
    return o;
  });
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int sq[4] = {vid(i, j, k), vid(i + 1, j, k), vid(i + 1, j + 1, k), vid(i, j + 1, k)};
        const int up = vid(0, 0, k + 1) - vid(0, 0, k);
        for (const auto& tri : {std::array<int, 3>{sq[0], sq[1], sq[2]}, std::array<int, 3>{sq[0], sq[2], sq[3]}}) {
          const int b[3] = {tri[0], tri[1], tri[2]}, t[3] = {tri[0] + up, tri[1] + up, tri[2] + up};
          std::vector<int> el{b[0], b[1], b[2], t[0], t[1], t[2]};
          for (const int* layer : {b, t})
            for (int e = 0; e < 3; ++e) el.push_back(m.node_of({layer[e], layer[(e + 1) % 3]}));
          for (int c = 0; c < 3; ++c) el.push_back(m.node_of({b[c], t[c]}));
          el.push_back(m.node_of({b[0], b[1], b[2]}));
          el.push_back(m.node_of({t[0], t[1], t[2]}));
          for (int e = 0; e < 3; ++e) el.push_back(m.node_of({b[e], b[(e + 1) % 3], t[e], t[(e + 1) % 3]}));
          el.push_back(m.node_of({b[0], b[1], b[2], t[0], t[1], t[2]}));
          m.elements.push_back(el);
        }
      }
  return m;
}

/// The global stiffness (3 DOFs per node) and the nodal lumped mass (one value per DOF) of the mesh.
inline void assemble_lumped(const LumpedMesh& m, double lambda, double mu, double rho, Eigen::SparseMatrix<double>& K,
                            Eigen::VectorXd& M) {
  const ElementKernel& k = element_kernel(m.shape);
  const int n = k.n_nodes, nd = 3 * n;
  const auto ndof = Eigen::Index(3 * m.nodes.size());
  std::vector<Eigen::Triplet<double>> t;
  M = Eigen::VectorXd::Zero(ndof);
  std::vector<double> X(static_cast<std::size_t>(nd)), Ke(static_cast<std::size_t>(nd) * static_cast<std::size_t>(nd)),
      ml(static_cast<std::size_t>(n));
  for (const auto& el : m.elements) {
    for (int a = 0; a < n; ++a)
      for (int d = 0; d < 3; ++d) X[std::size_t(3 * a + d)] = m.nodes[std::size_t(el[std::size_t(a)])][std::size_t(d)];
    k.stiffness(X.data(), lambda, mu, Ke.data());
    k.mass_nodal(X.data(), rho, ml.data());
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < 3; ++i) {
        M[3 * el[std::size_t(a)] + i] += ml[std::size_t(a)];
        for (int b = 0; b < n; ++b)
          for (int j = 0; j < 3; ++j)
            t.emplace_back(3 * el[std::size_t(a)] + i, 3 * el[std::size_t(b)] + j, Ke[std::size_t((3 * a + i) * nd + 3 * b + j)]);
      }
  }
  K.resize(ndof, ndof);
  K.setFromTriplets(t.begin(), t.end());
}

}  // namespace roadvib::fem::test
