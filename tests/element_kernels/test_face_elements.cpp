// Face elements: areas against closed forms, consistent nodal forces of a uniform traction (sum t A;
// tri3 t A/3 each; tri6 zero at the corners and t A/3 at mid-edges; quad4 t A/4; quad8 -t A/12 at the
// corners and t A/3 at mid-sides on a parallelogram: the classical results, Zienkiewicz-Taylor-Zhu 2013
// section 6.6), and the Lysmer-Kuhlemeyer dashpot: on a flat face with unit normal n the sum of all blocks
// is A [rho Cp n n^T + rho Cs (I - n n^T)] (Lysmer and Kuhlemeyer 1969); lumped blocks are the row sums.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "geometry.hpp"

namespace {

using namespace roadvib::fem;
using roadvib::fem::test::nodes_under;

constexpr Shape kFaces[] = {Shape::tri3, Shape::tri6, Shape::quad4, Shape::quad8, Shape::tri7};

// A flat face: reference (xi, eta) -> origin + xi e1 + eta e2 with e1, e2 in a tilted plane (affine, so
// triangles stay triangles and squares become parallelograms); area = measure |e1 x e2|.
const Eigen::Vector3d kO(0.3, -0.2, 1.1), kE1(1.2, 0.3, -0.4), kE2(-0.2, 0.9, 0.5);
std::array<double, 3> flat(const double* p) {
  const Eigen::Vector3d x = kO + p[0] * kE1 + p[1] * kE2;
  return {x[0], x[1], x[2]};
}
double flat_area(Shape s) { return test::reference_measure(s) * kE1.cross(kE2).norm(); }
Eigen::Vector3d flat_normal() { return kE1.cross(kE2).normalized(); }

TEST(Faces, Areas) {
  for (Shape s : kFaces) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    EXPECT_EQ(k.dim, 2);
    EXPECT_EQ(k.stiffness, nullptr);
    EXPECT_EQ(k.jacobian_determinants, nullptr);
    EXPECT_NEAR(k.area(nodes_under(k, flat).data()), flat_area(s), 1e-14);
  }
  // A planar quadrilateral that is not a parallelogram: area = |d1 x d2| / 2 (diagonals).
  const ElementKernel& k = element_kernel(Shape::quad4);
  const Eigen::Vector3d c[4] = {kO, kO + 1.3 * kE1, kO + 1.1 * kE1 + 0.8 * kE2, kO + 0.2 * kE1 + 1.4 * kE2};
  std::vector<double> X;
  for (const auto& p : c) X.insert(X.end(), {p[0], p[1], p[2]});
  EXPECT_NEAR(k.area(X.data()), 0.5 * (c[2] - c[0]).cross(c[3] - c[1]).norm(), 1e-14);
}

TEST(Faces, TractionLoads) {
  const Eigen::Vector3d t(1200.0, -300.0, -5000.0);
  for (Shape s : kFaces) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    const auto X = nodes_under(k, flat);
    const double A = flat_area(s);
    std::vector<double> f(static_cast<std::size_t>(3 * k.n_nodes));
    k.traction_load(X.data(), t.data(), f.data());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int a = 0; a < k.n_nodes; ++a) sum += Eigen::Vector3d(f[3 * a], f[3 * a + 1], f[3 * a + 2]);
    EXPECT_LT((sum - t * A).norm(), 1e-12 * t.norm() * A);
    const int corners = s == Shape::tri3 || s == Shape::tri6 || s == Shape::tri7 ? 3 : 4;
    double corner = 0, mid = 0;  // expected share of t A per corner and per mid-edge node
    switch (s) {
      case Shape::tri3: corner = 1.0 / 3.0; break;
      case Shape::tri6: corner = 0.0, mid = 1.0 / 3.0; break;
      case Shape::quad4: corner = 0.25; break;
      case Shape::quad8: corner = -1.0 / 12.0, mid = 1.0 / 3.0; break;
      case Shape::tri7: corner = 1.0 / 20.0, mid = 2.0 / 15.0; break;  // the nodal weights over the area
      default: break;
    }
    for (int a = 0; a < k.n_nodes; ++a) {
      const double share = s == Shape::tri7 && a == 6 ? 9.0 / 20.0 : (a < corners ? corner : mid);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(f[3 * a + i], share * t[i] * A, 1e-12 * t.norm() * A) << "node " << a;
    }
  }
}

TEST(Faces, DashpotTotalsAndLumping) {
  const double rcp = 1900.0 * 300.0, rcs = 1900.0 * 150.0;
  const Eigen::Vector3d n = flat_normal();
  const Eigen::Matrix3d expected_per_area = rcp * n * n.transpose() + rcs * (Eigen::Matrix3d::Identity() - n * n.transpose());
  for (Shape s : kFaces) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    const auto X = nodes_under(k, flat);
    const double A = flat_area(s);
    const int m = 3 * k.n_nodes;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> C(m, m);
    k.dashpot(X.data(), rcp, rcs, C.data());
    EXPECT_LT((C - C.transpose()).cwiseAbs().maxCoeff(), 1e-12 * rcp * A);
    Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
    for (int a = 0; a < k.n_nodes; ++a)
      for (int b = 0; b < k.n_nodes; ++b) total += C.block<3, 3>(3 * a, 3 * b);
    EXPECT_LT((total - A * expected_per_area).cwiseAbs().maxCoeff(), 1e-12 * rcp * A);
    // The normal is dx/dxi x dx/deta: a velocity along n is resisted by rho Cp, tangential by rho Cs.
    Eigen::VectorXd vn(m), vt(m);
    const Eigen::Vector3d tang = kE1.normalized();
    for (int a = 0; a < k.n_nodes; ++a) {
      vn.segment<3>(3 * a) = n;
      vt.segment<3>(3 * a) = tang;
    }
    EXPECT_NEAR(vn.dot(C * vn), rcp * A, 1e-12 * rcp * A);
    EXPECT_NEAR(vt.dot(C * vt), rcs * A, 1e-12 * rcp * A);
    if (!k.dashpot_lumped) {
      EXPECT_EQ(k.order, 2);  // zero (tri6) or negative (quad8) corner row sums: not offered
      continue;
    }
    std::vector<double> Cl(static_cast<std::size_t>(9 * k.n_nodes));
    k.dashpot_lumped(X.data(), rcp, rcs, Cl.data());
    for (int a = 0; a < k.n_nodes; ++a) {
      Eigen::Matrix3d row = Eigen::Matrix3d::Zero();
      for (int b = 0; b < k.n_nodes; ++b) row += C.block<3, 3>(3 * a, 3 * b);
      const Eigen::Matrix3d l = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(Cl.data() + 9 * a);
      EXPECT_LT((l - row).cwiseAbs().maxCoeff(), 1e-12 * rcp * A);
      EXPECT_LT((l - A / k.n_nodes * expected_per_area).cwiseAbs().maxCoeff(), 1e-12 * rcp * A);
    }
  }
}

}  // namespace
