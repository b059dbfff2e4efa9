// The mass-lumped P2+ elements from the code generator, the tetrahedron (tet15), its face (tri7) and the
// prism (wedge21), against what an element must satisfy independently of its code:
// - the nodal rule: positive weights, the reference measure, every shape function's integral, every
//   cubic integrated exactly (so that tet15's lumped mass sums to rho V also on a quadratically curved
//   element, whose det J is a cubic);
// - the patch test on a mesh of distorted straight-sided elements (a linear field is reproduced exactly);
// - energy conservation of the explicit central-difference scheme with the lumped mass on a free cube;
// - the lowest compressional mode of a cube on rollers against its closed form omega = pi Cp / L, the
//   error falling at least 12-fold when the element size halves (the optimal rate is h^4: 16-fold).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "geometry.hpp"
#include "lumped_meshes.hpp"

using namespace roadvib::fem;
using namespace roadvib::fem::test;

namespace {

double fact(int n) { return n <= 1 ? 1.0 : n * fact(n - 1); }
double line(int a) { return a % 2 ? 0.0 : 2.0 / (a + 1); }

/// The meshes of the two volume elements on the cube [0, L]^3, n cubes per side.
LumpedMesh cube_mesh(Shape s, int n, double L, double jitter = 0) {
  return s == Shape::tet15 ? tet15_cube(n, L, jitter) : wedge21_cube(n, L, jitter);
}

// Young's modulus 1e8 Pa, nu 0.3, rho 2000: Lame constants.
constexpr double kNu = 0.3, kE = 1e8, kRho = 2000;
constexpr double kLambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu)), kMu = kE / (2 * (1 + kNu));

class MassLumpedVolume : public ::testing::TestWithParam<Shape> {};

/// A mesh of the cube with its stiffness and nodal mass.
struct Assembled {
  LumpedMesh mesh;
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd M;
};
Assembled assembled(Shape s, int n, double L, double jitter = 0) {
  Assembled a{cube_mesh(s, n, L, jitter), {}, {}};
  assemble_lumped(a.mesh, kLambda, kMu, kRho, a.K, a.M);
  return a;
}

/// The rows and columns of K whose DOFs have an index (>= 0) in `index_of`, in that numbering.
Eigen::SparseMatrix<double> restricted(const Eigen::SparseMatrix<double>& K, const std::vector<int>& index_of, int n) {
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (index_of[std::size_t(it.row())] >= 0 && index_of[std::size_t(it.col())] >= 0)
        t.emplace_back(index_of[std::size_t(it.row())], index_of[std::size_t(it.col())], it.value());
  Eigen::SparseMatrix<double> R(n, n);
  R.setFromTriplets(t.begin(), t.end());
  return R;
}

}  // namespace

TEST(MassLumpedP2Plus, NodalRuleIsPositiveExactForCubicsAndForItsShapeFunctions) {
  for (Shape s : {Shape::tet15, Shape::tri7, Shape::wedge21}) {
    const ElementKernel& k = element_kernel(s);
    SCOPED_TRACE(k.name);
    ASSERT_NE(k.nodal_weights, nullptr);
    const int dim = k.dim;
    double sum = 0;
    for (int a = 0; a < k.n_nodes; ++a) {
      EXPECT_GT(k.nodal_weights[a], 0.0) << "node " << a;
      sum += k.nodal_weights[a];
    }
    EXPECT_NEAR(sum, reference_measure(s), 1e-15);
    // Every monomial of total degree <= 3 (exact integrals: a! b! c! / (a + b + c + dim)!); on the prism,
    // of degree <= 3 in (xi, eta) and in zeta (a! b! / (a + b + 2)! times the line's 2 / (c + 1)).
    const bool prism = s == Shape::wedge21;
    for (int a = 0; a <= 3; ++a)
      for (int b = 0; a + b <= 3; ++b)
        for (int c = 0; (prism ? c <= 3 : a + b + c <= 3) && (dim == 3 || c == 0); ++c) {
          double q = 0;
          for (int n = 0; n < k.n_nodes; ++n) {
            const double* x = k.nodes_xi + n * dim;
            q += k.nodal_weights[n] * std::pow(x[0], a) * std::pow(x[1], b) * (dim == 3 ? std::pow(x[2], c) : 1.0);
          }
          const double exact = prism ? fact(a) * fact(b) / fact(a + b + 2) * line(c)
                                     : fact(a) * fact(b) * fact(c) / fact(a + b + c + dim);
          EXPECT_NEAR(q, exact, 1e-16) << a << " " << b << " " << c;
        }
    // w_a = integral of N_a, by the element's own (exact) mass rule.
    std::vector<double> N(std::size_t(k.n_nodes)), integral(std::size_t(k.n_nodes), 0.0);
    for (int q = 0; q < k.mass_rule.n_points; ++q) {
      k.shape_values(k.mass_rule.xi + q * dim, N.data());
      for (int a = 0; a < k.n_nodes; ++a) integral[std::size_t(a)] += k.mass_rule.w[q] * N[std::size_t(a)];
    }
    for (int a = 0; a < k.n_nodes; ++a) EXPECT_NEAR(integral[std::size_t(a)], k.nodal_weights[a], 1e-15) << "N" << a;
  }
}

TEST(MassLumpedP2Plus, LumpedMassIsPositiveAndSumsToTheMassOnStraightAndCurvedElements) {
  const ElementKernel& k = element_kernel(Shape::tet15);
  // Straight: the affine map; curved: the quadratic (volume-preserving) map of the volume tests.
  const auto straight = nodes_under(k, affine);
  auto curve = [](const double* p) {
    auto x = affine(p);
    return std::array<double, 3>{x[0] + 0.3 * x[1] * x[1], x[1] + 0.2 * x[2] * x[2], x[2]};
  };
  const auto curved = nodes_under(k, curve);
  const double V = affine_det() / 6.0;  // both maps keep the volume
  for (const auto* X : {&straight, &curved}) {
    std::vector<double> ml(15);
    k.mass_nodal(X->data(), kRho, ml.data());
    double total = 0;
    for (int a = 0; a < 15; ++a) {
      EXPECT_GT(ml[std::size_t(a)], 0.0);
      total += ml[std::size_t(a)];
    }
    EXPECT_NEAR(total, kRho * V, 1e-12 * kRho * V);
    EXPECT_NEAR(k.volume(X->data()), V, 1e-13 * V);
  }
  // Straight: m_a = rho w_a det A.
  std::vector<double> ml(15);
  k.mass_nodal(straight.data(), kRho, ml.data());
  for (int a = 0; a < 15; ++a) EXPECT_NEAR(ml[std::size_t(a)], kRho * k.nodal_weights[a] * affine_det(), 1e-12 * kRho);
}

TEST_P(MassLumpedVolume, PatchTestOnDistortedElementsReproducesALinearField) {
  const Shape s = GetParam();
  const auto [m, K, M] = assembled(s, 2, 1.0, 0.15);
  const double A[3][3] = {{1e-3, 2e-4, -5e-4}, {3e-4, -8e-4, 1e-4}, {-2e-4, 6e-4, 9e-4}}, b[3] = {1e-4, -2e-4, 3e-4};
  auto exact = [&](std::size_t node, int i) {
    const auto& x = m.nodes[node];
    return b[i] + A[i][0] * x[0] + A[i][1] * x[1] + A[i][2] * x[2];
  };
  // Boundary nodes prescribed, the interior solved: K_ii u_i = -K_ib u_b.
  std::vector<int> interior_of(3 * m.nodes.size(), -1);
  int ni = 0;
  for (std::size_t a = 0; a < m.nodes.size(); ++a)
    if (!m.boundary[a])
      for (int i = 0; i < 3; ++i) interior_of[3 * a + std::size_t(i)] = ni++;
  ASSERT_GT(ni, 100);
  Eigen::VectorXd ub = Eigen::VectorXd::Zero(K.rows());
  for (std::size_t a = 0; a < m.nodes.size(); ++a)
    if (m.boundary[a])
      for (int i = 0; i < 3; ++i) ub[Eigen::Index(3 * a) + i] = exact(a, i);
  const Eigen::VectorXd rhs_full = -(K * ub);
  const Eigen::SparseMatrix<double> Kii = restricted(K, interior_of, ni);
  Eigen::VectorXd rhs(ni);
  for (std::size_t r = 0; r < interior_of.size(); ++r)
    if (interior_of[r] >= 0) rhs[interior_of[r]] = rhs_full[Eigen::Index(r)];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(Kii);
  ASSERT_EQ(solver.info(), Eigen::Success);
  const Eigen::VectorXd ui = solver.solve(rhs);
  double worst = 0;
  for (std::size_t a = 0; a < m.nodes.size(); ++a)
    for (int i = 0; i < 3; ++i)
      if (interior_of[3 * a + std::size_t(i)] >= 0)
        worst = std::max(worst, std::abs(ui[interior_of[3 * a + std::size_t(i)]] - exact(a, i)));
  std::printf("%s patch test, %zu elements: worst interior error %.3g m (field ~1e-3 m)\n", element_kernel(s).name,
              m.elements.size(), worst);
  EXPECT_LT(worst, 1e-14);
}

TEST_P(MassLumpedVolume, CentralDifferenceWithTheLumpedMassConservesEnergyOnAFreeCube) {
  const Shape s = GetParam();
  const auto [m, K, M] = assembled(s, 2, 2.0, 0.1);
  ASSERT_GT(M.minCoeff(), 0.0);
  // Stable step from the largest eigenvalue of M^-1 K (power iteration): dt = 0.9 * 2 / sqrt(lambda_max).
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(K.rows(), 1.0, 2.0);
  double lmax = 0;
  for (int it = 0; it < 300; ++it) {
    const Eigen::VectorXd y = (K * x).cwiseQuotient(M);
    lmax = y.norm() / x.norm();
    x = y / y.norm();
  }
  const double dt = 0.9 * 2.0 / std::sqrt(lmax * 1.02);
  // A smooth initial displacement, at rest: u_{n+1} = 2 u_n - u_{n-1} - dt^2 M^-1 K u_n.
  Eigen::VectorXd u0(K.rows());
  for (std::size_t a = 0; a < m.nodes.size(); ++a) {
    const auto& p = m.nodes[a];
    u0[Eigen::Index(3 * a)] = 1e-4 * std::sin(1.3 * p[1]) * p[2];
    u0[Eigen::Index(3 * a + 1)] = 1e-4 * p[0] * p[0];
    u0[Eigen::Index(3 * a + 2)] = -1e-4 * std::cos(0.7 * p[0] + p[1]);
  }
  Eigen::VectorXd u_prev = u0, u = u0 - 0.5 * dt * dt * (K * u0).cwiseQuotient(M);
  // The conserved energy of the leapfrog: 1/2 v^T M v + 1/2 u_n^T K u_{n+1}, v = (u_{n+1} - u_n) / dt.
  auto energy = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const Eigen::VectorXd v = (b - a) / dt;
    return 0.5 * v.dot(M.cwiseProduct(v)) + 0.5 * a.dot(K * b);
  };
  const double e0 = energy(u_prev, u);
  ASSERT_GT(e0, 0);
  double worst = 0;
  for (int n = 0; n < 3000; ++n) {
    const Eigen::VectorXd next = 2 * u - u_prev - dt * dt * (K * u).cwiseQuotient(M);
    u_prev = u, u = next;
    worst = std::max(worst, std::abs(energy(u_prev, u) - e0) / e0);
  }
  std::printf("%s free cube, 3000 steps at 0.9 of the stable step: energy drift %.3g of the initial\n",
              element_kernel(s).name, worst);
  EXPECT_LT(worst, 1e-10);
}

TEST_P(MassLumpedVolume, CubeOnRollersCompressionalModeConvergesToItsClosedForm) {
  // On rollers (zero normal displacement, free tangential traction on every face) u_x = sin(pi x / L) is an
  // exact mode of the cube with omega = pi Cp / L. The discrete eigenvalue nearest to it, by inverse
  // iteration with that shift from the interpolated mode, with the lumped mass.
  const double L = 4.0, cp = std::sqrt((kLambda + 2 * kMu) / kRho), omega = std::numbers::pi * cp / L;
  const Shape s = GetParam();
  double previous = 0;
  for (int n : {2, 4}) {  // one cube per side is not yet in the asymptotic range (tet15: +0.6 %, then -0.15 %)
    const auto [m, K, M] = assembled(s, n, L);
    // Keep the DOFs that the rollers leave free.
    std::vector<int> keep(3 * m.nodes.size(), -1);
    int nk = 0;
    for (std::size_t a = 0; a < m.nodes.size(); ++a)
      for (int i = 0; i < 3; ++i) {
        const double xi = m.nodes[a][std::size_t(i)];
        if (std::abs(xi) > 1e-9 * L && std::abs(xi - L) > 1e-9 * L) keep[3 * a + std::size_t(i)] = nk++;
      }
    const double shift = omega * omega;
    Eigen::VectorXd Mk(nk), y(nk);
    for (std::size_t r = 0; r < keep.size(); ++r)
      if (keep[r] >= 0) {
        Mk[keep[r]] = M[Eigen::Index(r)];
        const std::size_t a = r / 3;
        y[keep[r]] = r % 3 == 0 ? std::sin(std::numbers::pi * m.nodes[a][0] / L) : 0.0;
      }
    const Eigen::SparseMatrix<double> Kk = restricted(K, keep, nk);
    Eigen::SparseMatrix<double> A = Kk;
    for (int r = 0; r < nk; ++r) A.coeffRef(r, r) -= shift * Mk[r];
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
    ASSERT_EQ(lu.info(), Eigen::Success);
    double lambda_h = 0;
    for (int it = 0; it < 8; ++it) {
      y = lu.solve(Mk.cwiseProduct(y));
      y /= std::sqrt(y.dot(Mk.cwiseProduct(y)));
      lambda_h = y.dot(Kk * y);  // Rayleigh quotient (y^T M y = 1)
    }
    const double err = std::abs(std::sqrt(lambda_h) / omega - 1);
    std::printf("%s cube on rollers, %d^3 cubes (%zu elements, h = %g m): omega_h / omega - 1 = %.3e%s\n",
                element_kernel(s).name, n,
                m.elements.size(), L / n, std::sqrt(lambda_h) / omega - 1,
                previous > 0 ? (" (ratio " + std::to_string(previous / err) + ")").c_str() : "");
    if (previous > 0) {
      EXPECT_GT(previous / err, 12.0) << "the error must fall at least 12-fold as h halves (h^4: 16)";
    }
    previous = err;
  }
  EXPECT_LT(previous, 2e-4);  // tet15: 8.9e-5 at h = L / 4
}

INSTANTIATE_TEST_SUITE_P(P2Plus, MassLumpedVolume, ::testing::Values(Shape::tet15, Shape::wedge21),
                         [](const ::testing::TestParamInfo<Shape>& i) { return std::string(element_kernel(i.param).name); });
