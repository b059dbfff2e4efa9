// Shape functions (partition of unity, Kronecker delta at the reference nodes, gradients against central
// finite differences) and quadrature rules (monomials up to the stated degree against the closed forms
// a! b! c! / (a + b + c + d)! on simplices and 2/(a + 1) per variable on [-1, 1]; Stroud 1971), the reference
// centroid and the inside test for every shape.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry.hpp"

namespace {

using namespace roadvib::fem;
using roadvib::fem::test::interior_points;

double fact(int n) { return n <= 1 ? 1.0 : n * fact(n - 1); }
double line(int a) { return a % 2 ? 0.0 : 2.0 / (a + 1); }

// Exact integral of xi^a eta^b zeta^c over the reference element of s.
double monomial(Shape s, int a, int b, int c) {
  switch (s) {
    case Shape::tet4:
    case Shape::tet10:
    case Shape::tet15: return fact(a) * fact(b) * fact(c) / fact(a + b + c + 3);
    case Shape::wedge6:
    case Shape::wedge15:
    case Shape::wedge21: return fact(a) * fact(b) / fact(a + b + 2) * line(c);
    case Shape::hex8: return line(a) * line(b) * line(c);
    case Shape::tri3:
    case Shape::tri6:
    case Shape::tri7: return c ? 0.0 : fact(a) * fact(b) / fact(a + b + 2);
    case Shape::quad4:
    case Shape::quad8: return c ? 0.0 : line(a) * line(b);
  }
  return 0;
}

// Is xi^a eta^b zeta^c within the stated degree of a rule on shape s?
bool within(Shape s, int a, int b, int c, int degree) {
  switch (s) {
    case Shape::tet4:
    case Shape::tet10:
    case Shape::tet15:
    case Shape::tri3:
    case Shape::tri6:
    case Shape::tri7: return a + b + c <= degree;
    case Shape::wedge6:
    case Shape::wedge15:
    case Shape::wedge21: return a + b <= degree && c <= degree;
    default: return a <= degree && b <= degree && c <= degree;
  }
}

TEST(ShapeFunctions, PartitionOfUnityAndKroneckerDelta) {
  for (Shape s : kAllShapes) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    ASSERT_EQ(k.shape, s);
    std::vector<double> N(static_cast<std::size_t>(k.n_nodes));
    for (int b = 0; b < k.n_nodes; ++b) {
      k.shape_values(k.nodes_xi + b * k.dim, N.data());
      for (int a = 0; a < k.n_nodes; ++a) EXPECT_NEAR(N[a], a == b ? 1.0 : 0.0, 4e-15) << "N" << a << " at node " << b;
    }
    for (const auto& p : interior_points(s)) {
      k.shape_values(p.data(), N.data());
      double sum = 0;
      for (double v : N) sum += v;
      EXPECT_NEAR(sum, 1.0, 4e-15);
    }
  }
}

TEST(ShapeFunctions, GradientsAgainstFiniteDifferences) {
  const double h = 1e-6;
  for (Shape s : kAllShapes) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    const std::size_t n = static_cast<std::size_t>(k.n_nodes);
    std::vector<double> dN(n * static_cast<std::size_t>(k.dim)), Np(n), Nm(n);
    for (const auto& p : interior_points(s)) {
      k.shape_gradients(p.data(), dN.data());
      double gsum[3] = {0, 0, 0};
      for (int j = 0; j < k.dim; ++j) {
        auto pp = p, pm = p;
        pp[j] += h;
        pm[j] -= h;
        k.shape_values(pp.data(), Np.data());
        k.shape_values(pm.data(), Nm.data());
        for (int a = 0; a < k.n_nodes; ++a) {
          EXPECT_NEAR(dN[a * k.dim + j], (Np[a] - Nm[a]) / (2 * h), 1e-8) << "dN" << a << "/dxi" << j;
          gsum[j] += dN[a * k.dim + j];
        }
        EXPECT_NEAR(gsum[j], 0.0, 1e-14);  // derivative of the partition of unity
      }
    }
  }
}

TEST(Quadrature, MonomialsUpToTheStatedDegree) {
  for (Shape s : kAllShapes) {
    const ElementKernel& k = element_kernel(s);
    for (const QuadratureRule* r : {&k.stiffness_rule, &k.mass_rule}) {
      if (r->n_points == 0) continue;
      SCOPED_TRACE(std::string(k.name) + (r == &k.mass_rule ? " mass rule" : " stiffness rule"));
      ASSERT_GE(r->degree, r == &k.mass_rule ? 2 * k.order : 2 * k.order - 2);
      int checked = 0;
      const int cmax = k.dim == 3 ? r->degree : 0;
      for (int a = 0; a <= r->degree; ++a)
        for (int b = 0; b <= r->degree; ++b)
          for (int c = 0; c <= cmax; ++c) {
            if (!within(s, a, b, c, r->degree)) continue;
            double v = 0;
            for (int q = 0; q < r->n_points; ++q) {
              const double* x = r->xi + q * k.dim;
              v += r->w[q] * std::pow(x[0], a) * std::pow(x[1], b) * (k.dim == 3 ? std::pow(x[2], c) : 1.0);
            }
            EXPECT_NEAR(v, monomial(s, a, b, c), 4e-15) << "xi^" << a << " eta^" << b << " zeta^" << c;
            ++checked;
          }
      EXPECT_GT(checked, 0);
    }
  }
}

TEST(ReferenceElement, CentroidAndInsideTest) {
  for (Shape s : kAllShapes) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    // The centroid against the mass rule (exact for degree >= 1): sum_q w xi_q / sum_q w.
    for (int j = 0; j < k.dim; ++j) {
      double m = 0, w = 0;
      for (int q = 0; q < k.mass_rule.n_points; ++q) {
        m += k.mass_rule.w[q] * k.mass_rule.xi[q * k.dim + j];
        w += k.mass_rule.w[q];
      }
      EXPECT_NEAR(k.centre[j], m / w, 1e-15) << "coordinate " << j;
    }
    EXPECT_TRUE(k.contains(k.centre, 0.0));
    for (const auto& p : interior_points(s)) EXPECT_TRUE(k.contains(p.data(), 0.0));
    // The nodes lie on the boundary (but the centroid node of tet15 and tri7): inside, and outside once moved
    // away from the centroid by 1e-6 of the distance, unless tol allows for it.
    for (int a = 0; a < k.n_nodes; ++a) {
      const double* x = k.nodes_xi + a * k.dim;
      double out[3] = {0, 0, 0}, distance = 0;
      for (int j = 0; j < k.dim; ++j) out[j] = x[j] + 1e-6 * (x[j] - k.centre[j]), distance += std::abs(x[j] - k.centre[j]);
      EXPECT_TRUE(k.contains(x, 0.0)) << "node " << a;
      if (distance < 1e-14) continue;  // the centroid node
      EXPECT_FALSE(k.contains(out, 0.0)) << "node " << a;
      EXPECT_TRUE(k.contains(out, 1e-5)) << "node " << a;
    }
  }
}

}  // namespace
