// Volume elements: stiffness (symmetry, rigid-body modes give no force, exactly six zero eigenvalues, the
// strain energy of a linear displacement field = V (lambda tr(eps)^2 / 2 + mu eps:eps) on distorted
// elements), consistent mass (symmetry, total rho V per direction, tet4 closed form rho V (1 + delta_ab)/20,
// Zienkiewicz-Taylor-Zhu eq. 16.46), volumes against closed forms of distorted and curved elements, row-sum
// lumped masses, det J at the mass rule's points, and agreement with the hand-written Eigen loop (loop_kernels.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <numeric>

#include "geometry.hpp"
#include "loop_kernels.hpp"

namespace {

using namespace roadvib::fem;
using roadvib::fem::test::affine;
using roadvib::fem::test::affine_det;
using roadvib::fem::test::nodes_under;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr Shape kVolumes[] = {Shape::tet4, Shape::tet10, Shape::wedge6, Shape::wedge15, Shape::hex8};
constexpr double kLambda = 2.1e8, kMu = 0.9e8, kRho = 1900.0;

// A non-affine distortion of the reference element whose exact volume is known:
//  tetrahedra: x = affine(xi) then the shear (x + 0.3 y^2, y + 0.2 z^2, z) (det 1: volume kept; tet4 stays affine);
//  hexahedron: base 2 x 1.5 at z = 0, top corners raised to heights h_a (bilinear top): V = 3 mean(h);
//  wedges: base triangle (0,0) (2,0) (0.5,1.5) at z = 0, the top at z = q(x, y) (linear for wedge6,
//  quadratic for wedge15): V = integral of q over the triangle (vertex / mid-edge rule, exact).
struct Distorted {
  std::vector<double> X;
  double volume;
};

Distorted distorted(const ElementKernel& k) {
  switch (k.shape) {
    case Shape::tet4:
    case Shape::tet10:
    case Shape::tet15: {
      auto f = [](const double* p) {
        auto x = affine(p);
        return std::array<double, 3>{x[0] + 0.3 * x[1] * x[1], x[1] + 0.2 * x[2] * x[2], x[2]};
      };
      // tet4 interpolates the map linearly: its volume is that of the mapped corners.
      auto X = nodes_under(k, f);
      double V = affine_det() / 6.0;
      if (k.shape == Shape::tet4) {
        Eigen::Matrix3d E;
        for (int c = 0; c < 3; ++c)
          for (int i = 0; i < 3; ++i) E(i, c) = X[3 * (c + 1) + i] - X[i];
        V = E.determinant() / 6.0;
      }
      return {X, V};
    }
    case Shape::hex8: {
      const double h[4] = {1.0, 1.4, 0.7, 1.9};
      auto f = [&](const double* p) {
        const double x = 1.0 + p[0], y = 0.75 * (1.0 + p[1]);
        // bilinear height of the top at (x, y), times (1 + zeta)/2
        const double s = (1 + p[0]) / 2, t = (1 + p[1]) / 2;
        const double top = h[0] * (1 - s) * (1 - t) + h[1] * s * (1 - t) + h[2] * s * t + h[3] * (1 - s) * t;
        return std::array<double, 3>{x, y, top * (1 + p[2]) / 2};
      };
      return {nodes_under(k, f), 3.0 * (h[0] + h[1] + h[2] + h[3]) / 4.0};
    }
    case Shape::wedge6:
    case Shape::wedge15:
    case Shape::wedge21: {
      const bool quad = k.shape != Shape::wedge6;
      auto q = [quad](double x, double y) { return 1.0 + 0.2 * x - 0.3 * y + (quad ? 0.25 * x * x + 0.1 * x * y - 0.2 * y * y : 0.0); };
      auto f = [&](const double* p) {
        const double x = 2.0 * p[0] + 0.5 * p[1], y = 1.5 * p[1];
        return std::array<double, 3>{x, y, q(x, y) * (1 + p[2]) / 2};
      };
      const double A = 0.5 * 2.0 * 1.5;
      // Exact for quadratics: A/3 (sum at mid-edges); for linear q it equals A/3 (sum at vertices).
      const double V = A / 3.0 * (q(1.0, 0.0) + q(1.25, 0.75) + q(0.25, 0.75));
      return {nodes_under(k, f), V};
    }
    default: break;
  }
  return {};
}

// Rigid-body modes at X: translations and the linearised rotations u = w x x.
std::vector<Eigen::VectorXd> rigid_modes(const std::vector<double>& X) {
  const int n = static_cast<int>(X.size());
  std::vector<Eigen::VectorXd> m;
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    for (int a = 0; a < n / 3; ++a) u[3 * a + d] = 1.0;
    m.push_back(u);
  }
  for (int d = 0; d < 3; ++d) {
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    w[d] = 1.0;
    Eigen::VectorXd u(n);
    for (int a = 0; a < n / 3; ++a) u.segment<3>(3 * a) = w.cross(Eigen::Vector3d(X[3 * a], X[3 * a + 1], X[3 * a + 2]));
    m.push_back(u);
  }
  return m;
}

Mat stiffness(const ElementKernel& k, const std::vector<double>& X) {
  Mat K(3 * k.n_nodes, 3 * k.n_nodes);
  k.stiffness(X.data(), kLambda, kMu, K.data());
  return K;
}

Mat mass(const ElementKernel& k, const std::vector<double>& X) {
  Mat M(3 * k.n_nodes, 3 * k.n_nodes);
  k.mass(X.data(), kRho, M.data());
  return M;
}

TEST(Stiffness, SymmetricRigidModesAndSixZeroEigenvalues) {
  for (Shape s : kVolumes) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    for (const auto& X : {nodes_under(k, affine), distorted(k).X}) {
      const Mat K = stiffness(k, X);
      const double scale = K.cwiseAbs().maxCoeff();
      EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-14 * scale);
      for (const auto& u : rigid_modes(X)) EXPECT_LT((K * u).cwiseAbs().maxCoeff(), 1e-11 * scale * u.cwiseAbs().maxCoeff());
      const Eigen::SelfAdjointEigenSolver<Mat> es(K);
      const auto& ev = es.eigenvalues();
      int zero = 0;
      for (int i = 0; i < ev.size(); ++i) zero += std::abs(ev[i]) < 1e-10 * ev.cwiseAbs().maxCoeff();
      EXPECT_EQ(zero, 6) << "zero-energy modes";
      EXPECT_GT(ev.minCoeff(), -1e-10 * ev.cwiseAbs().maxCoeff()) << "K must be positive semi-definite";
    }
  }
}

// u = G x + c: eps = sym(G) constant; 1/2 u^T K u = V (lambda/2 tr(eps)^2 + mu eps:eps).
TEST(Stiffness, LinearFieldGivesTheExactStrainEnergy) {
  Eigen::Matrix3d G;
  G << 1e-3, -4e-4, 2.5e-4, 3e-4, -7e-4, 5e-4, -2e-4, 6e-4, 9e-4;
  const Eigen::Matrix3d eps = 0.5 * (G + G.transpose());
  const double density = 0.5 * kLambda * eps.trace() * eps.trace() + kMu * (eps.array() * eps.array()).sum();
  for (Shape s : kVolumes) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    // Tetrahedra and the quadratic wedge on a general affine map (their stiffness rule is exact there);
    // hex8 and wedge6 on the non-affine distortion (det J stays within their rules' degree).
    const bool curved = s == Shape::hex8 || s == Shape::wedge6;
    const auto d = distorted(k);
    const std::vector<double> X = curved ? d.X : nodes_under(k, affine);
    const double V = curved ? d.volume : affine_det() * test::reference_measure(s);
    Eigen::VectorXd u(3 * k.n_nodes);
    for (int a = 0; a < k.n_nodes; ++a)
      u.segment<3>(3 * a) = G * Eigen::Vector3d(X[3 * a], X[3 * a + 1], X[3 * a + 2]) + Eigen::Vector3d(1e-4, -2e-4, 3e-4);  // a translation of the size of G x: no cancellation
    const Mat K = stiffness(k, X);
    EXPECT_NEAR(0.5 * u.dot(K * u), V * density, 1e-12 * V * density);
  }
}

TEST(Mass, SymmetricTotalAndVolumes) {
  for (Shape s : kVolumes) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    const auto d = distorted(k);
    const double Va = affine_det() * test::reference_measure(s);
    EXPECT_NEAR(k.volume(nodes_under(k, affine).data()), Va, 1e-14 * Va);
    EXPECT_NEAR(k.volume(d.X.data()), d.volume, 1e-13 * d.volume);
    const Mat M = mass(k, d.X);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14 * M.cwiseAbs().maxCoeff());
    for (int i = 0; i < 3; ++i) {
      double total = 0;
      for (int a = 0; a < k.n_nodes; ++a)
        for (int b = 0; b < k.n_nodes; ++b) {
          total += M(3 * a + i, 3 * b + i);
          for (int j = 0; j < 3; ++j)
            if (j != i) {
              EXPECT_EQ(M(3 * a + i, 3 * b + j), 0.0);
            }
        }
      EXPECT_NEAR(total, kRho * d.volume, 1e-13 * kRho * d.volume) << "direction " << i;
    }
    // An inverted element has a negative signed volume (the caller's check).
    auto Xi = nodes_under(k, affine);
    for (std::size_t a = 0; a < Xi.size(); a += 3) Xi[a] = -Xi[a];
    EXPECT_LT(k.volume(Xi.data()), 0.0);
  }
}

TEST(Mass, Tet4ClosedForm) {
  const ElementKernel& k = element_kernel(Shape::tet4);
  const auto X = nodes_under(k, affine);
  const Mat M = mass(k, X);
  const double V = affine_det() / 6.0;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) EXPECT_NEAR(M(3 * a + 1, 3 * b + 1), kRho * V * (a == b ? 2.0 : 1.0) / 20.0, 1e-13 * kRho * V);
}

TEST(Mass, RowSumLumping) {
  for (Shape s : kVolumes) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    const auto d = distorted(k);
    const Mat M = mass(k, d.X);
    std::vector<double> rows(static_cast<std::size_t>(k.n_nodes), 0.0);
    for (int a = 0; a < k.n_nodes; ++a)
      for (int b = 0; b < 3 * k.n_nodes; ++b) rows[a] += M(3 * a, b);
    if (!k.mass_lumped) {
      // Not offered: some row sums are not positive (tet10: the vertices get -rho V / 20).
      EXPECT_TRUE(s == Shape::tet10 || s == Shape::wedge15);
      EXPECT_LE(*std::min_element(rows.begin(), rows.end()), 0.0);
      if (s == Shape::tet10) {
        const auto Xa = nodes_under(k, affine);
        const Mat Ma = mass(k, Xa);
        const double V = affine_det() / 6.0;
        for (int a = 0; a < 4; ++a) EXPECT_NEAR(Ma.row(3 * a).sum(), -kRho * V / 20.0, 1e-13 * kRho * V);
      }
      continue;
    }
    std::vector<double> ml(static_cast<std::size_t>(k.n_nodes));
    k.mass_lumped(d.X.data(), kRho, ml.data());
    for (int a = 0; a < k.n_nodes; ++a) {
      EXPECT_NEAR(ml[a], rows[a], 1e-13 * kRho * d.volume);
      EXPECT_GT(ml[a], 0.0);
    }
    EXPECT_NEAR(std::accumulate(ml.begin(), ml.end(), 0.0), kRho * d.volume, 1e-13 * kRho * d.volume);
    if (s == Shape::tet4 || s == Shape::hex8) {
      const auto Xa = nodes_under(k, affine);
      k.mass_lumped(Xa.data(), kRho, ml.data());
      const double V = affine_det() * test::reference_measure(s);
      for (double m : ml) EXPECT_NEAR(m, kRho * V / k.n_nodes, 1e-13 * kRho * V);
    }
  }
}

template <int N>
void compare_with_loop(const ElementKernel& k) {
  SCOPED_TRACE(k.name);
  const test::LoopKernel<N> loop(k);
  const auto X = distorted(k).X;
  Mat K(3 * N, 3 * N), L(3 * N, 3 * N);
  k.stiffness(X.data(), kLambda, kMu, K.data());
  loop.stiffness(X.data(), kLambda, kMu, L.data());
  EXPECT_LT((K - L).cwiseAbs().maxCoeff(), 1e-12 * K.cwiseAbs().maxCoeff());
  k.mass(X.data(), kRho, K.data());
  loop.mass(X.data(), kRho, L.data());
  EXPECT_LT((K - L).cwiseAbs().maxCoeff(), 1e-12 * K.cwiseAbs().maxCoeff());
}

TEST(Generated, AgreesWithTheHandWrittenLoop) {
  compare_with_loop<4>(element_kernel(Shape::tet4));
  compare_with_loop<10>(element_kernel(Shape::tet10));
  compare_with_loop<6>(element_kernel(Shape::wedge6));
  compare_with_loop<15>(element_kernel(Shape::wedge15));
  compare_with_loop<8>(element_kernel(Shape::hex8));
}

TEST(Kernels, FaceFunctionsAreNullOnVolumes) {
  for (Shape s : kVolumes) {
    const ElementKernel& k = element_kernel(s);
    EXPECT_EQ(k.dim, 3);
    EXPECT_EQ(k.traction_load, nullptr);
    EXPECT_EQ(k.dashpot, nullptr);
    EXPECT_EQ(k.area, nullptr);
    EXPECT_NE(k.stiffness, nullptr);
    EXPECT_NE(k.jacobian_determinants, nullptr);
  }
}

TEST(Jacobian, DeterminantsAtTheMassRulePoints) {
  // det J from the shape gradients (J_ik = sum_a X_ai dN_a/dxi_k) at each point of the mass rule; their
  // weighted sum is the signed volume; on an affine map every one is det A.
  for (Shape s : kVolumes) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    const auto d = distorted(k);
    const int nq = k.mass_rule.n_points;
    std::vector<double> det(static_cast<std::size_t>(nq)), dN(static_cast<std::size_t>(3 * k.n_nodes));
    k.jacobian_determinants(d.X.data(), det.data());
    double v = 0;
    for (int q = 0; q < nq; ++q) {
      k.shape_gradients(k.mass_rule.xi + 3 * q, dN.data());
      Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
      for (int a = 0; a < k.n_nodes; ++a)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) J(i, j) += d.X[static_cast<std::size_t>(3 * a + i)] * dN[static_cast<std::size_t>(3 * a + j)];
      EXPECT_NEAR(det[static_cast<std::size_t>(q)], J.determinant(), 1e-13 * std::abs(J.determinant())) << "point " << q;
      v += k.mass_rule.w[q] * det[static_cast<std::size_t>(q)];
    }
    EXPECT_NEAR(v, k.volume(d.X.data()), 1e-14 * d.volume);
    k.jacobian_determinants(nodes_under(k, affine).data(), det.data());
    for (double x : det) EXPECT_NEAR(x, affine_det(), 1e-14);
  }
}

}  // namespace
