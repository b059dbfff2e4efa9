// Test geometry for the element kernels: reference nodes of a kernel mapped into physical space, by an
// affine map or a (volume-preserving) quadratic one, and small helpers.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "roadvib/fem/element_kernel.hpp"

namespace roadvib::fem::test {

using Map3 = std::function<std::array<double, 3>(const double* xi)>;

/// Nodal coordinates X[3a + i] of kernel k under the map f of its reference coordinates (dim 2 or 3;
/// for faces xi[2] = 0 is passed).
inline std::vector<double> nodes_under(const ElementKernel& k, const Map3& f) {
  std::vector<double> X;
  for (int a = 0; a < k.n_nodes; ++a) {
    double p[3] = {0, 0, 0};
    for (int j = 0; j < k.dim; ++j) p[j] = k.nodes_xi[a * k.dim + j];
    const auto x = f(p);
    X.insert(X.end(), x.begin(), x.end());
  }
  return X;
}

/// A fixed general affine map x = A xi + b with det A > 0 (no symmetry of any kind).
inline std::array<double, 3> affine(const double* p) {
  static const double A[3][3] = {{1.3, 0.21, -0.17}, {0.12, 0.94, 0.33}, {-0.25, 0.18, 1.12}};
  static const double b[3] = {0.4, -1.1, 2.3};
  std::array<double, 3> x{};
  for (int i = 0; i < 3; ++i) x[i] = b[i] + A[i][0] * p[0] + A[i][1] * p[1] + A[i][2] * p[2];
  return x;
}
inline double affine_det() {
  const double A[3][3] = {{1.3, 0.21, -0.17}, {0.12, 0.94, 0.33}, {-0.25, 0.18, 1.12}};
  return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
         A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
}

/// Reference measure of the volume / face families.
inline double reference_measure(Shape s) {
  switch (s) {
    case Shape::tet4:
    case Shape::tet10:
    case Shape::tet15: return 1.0 / 6.0;
    case Shape::wedge6:
    case Shape::wedge15:
    case Shape::wedge21: return 1.0;
    case Shape::hex8: return 8.0;
    case Shape::tri3:
    case Shape::tri6:
    case Shape::tri7: return 0.5;
    case Shape::quad4:
    case Shape::quad8: return 4.0;
  }
  return 0;
}

/// Interior points of the reference element (a few, fixed).
inline std::vector<std::array<double, 3>> interior_points(Shape s) {
  switch (s) {
    case Shape::tet4:
    case Shape::tet10:
    case Shape::tet15: return {{0.1, 0.2, 0.3}, {0.25, 0.25, 0.25}, {0.6, 0.1, 0.05}};
    case Shape::wedge6:
    case Shape::wedge15:
    case Shape::wedge21: return {{0.1, 0.2, -0.7}, {0.3, 0.3, 0.1}, {0.6, 0.1, 0.8}};
    case Shape::hex8: return {{0.1, -0.2, 0.3}, {-0.7, 0.5, -0.9}, {0.8, 0.85, 0.05}};
    case Shape::tri3:
    case Shape::tri6:
    case Shape::tri7: return {{0.1, 0.2, 0}, {0.3, 0.3, 0}, {0.7, 0.1, 0}};
    case Shape::quad4:
    case Shape::quad8: return {{0.1, -0.2, 0}, {-0.7, 0.5, 0}, {0.8, 0.85, 0}};
  }
  return {};
}

}  // namespace roadvib::fem::test
