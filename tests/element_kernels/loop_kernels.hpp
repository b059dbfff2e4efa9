// Hand-written element stiffness and mass (Eigen fixed-size loops over the quadrature points of a
// kernel's rules, shape gradients tabulated once from the kernel's shape_gradients), the same
// formulas as the generated code (Hughes 2000, section 2.9): the cross-check of the generated kernels in
// the tests and the competitor of the generated code in bench/element_kernels.cpp.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <vector>

#include "roadvib/fem/element_kernel.hpp"

namespace roadvib::fem::test {

template <int N>
class LoopKernel {
 public:
  using Grad = Eigen::Matrix<double, N, 3>;
  explicit LoopKernel(const ElementKernel& k) {
    tabulate(k, k.stiffness_rule, dN_k_, w_k_, nullptr);
    tabulate(k, k.mass_rule, dN_m_, w_m_, &N_m_);
  }
  /// K = sum_q w |det J| (lambda g_a g_b^T + mu g_b g_a^T + mu g_a.g_b I), 3N x 3N row-major.
  void stiffness(const double* X, double lambda, double mu, double* Ke) const {
    Eigen::Map<const Eigen::Matrix<double, N, 3, Eigen::RowMajor>> x(X);
    Eigen::Map<Eigen::Matrix<double, 3 * N, 3 * N, Eigen::RowMajor>> K(Ke);
    K.setZero();
    for (std::size_t q = 0; q < w_k_.size(); ++q) {
      const Eigen::Matrix3d J = x.transpose() * dN_k_[q];  // J_ik = dx_i/dxi_k
      const double det = J.determinant();
      const Grad G = dN_k_[q] * J.inverse();               // G_ai = dN_a/dx_i
      const double c = w_k_[q] * std::abs(det);
      for (int a = 0; a < N; ++a)
        for (int b = 0; b < N; ++b) {
          const Eigen::Vector3d ga = G.row(a).transpose(), gb = G.row(b).transpose();
          K.template block<3, 3>(3 * a, 3 * b) += c * (lambda * ga * gb.transpose() + mu * gb * ga.transpose() +
                                                       mu * ga.dot(gb) * Eigen::Matrix3d::Identity());
        }
    }
  }
  /// M = rho sum_q w |det J| N_a N_b I3.
  void mass(const double* X, double rho, double* Me) const {
    Eigen::Map<const Eigen::Matrix<double, N, 3, Eigen::RowMajor>> x(X);
    Eigen::Map<Eigen::Matrix<double, 3 * N, 3 * N, Eigen::RowMajor>> M(Me);
    Eigen::Matrix<double, N, N> m = Eigen::Matrix<double, N, N>::Zero();
    for (std::size_t q = 0; q < w_m_.size(); ++q) {
      const Eigen::Matrix3d J = x.transpose() * dN_m_[q];
      m += (rho * w_m_[q] * std::abs(J.determinant())) * N_m_[q] * N_m_[q].transpose();
    }
    M.setZero();
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < N; ++b)
        for (int i = 0; i < 3; ++i) M(3 * a + i, 3 * b + i) = m(a, b);
  }

 private:
  static void tabulate(const ElementKernel& k, const QuadratureRule& r, std::vector<Grad>& dN, std::vector<double>& w,
                       std::vector<Eigen::Matrix<double, N, 1>>* Nv) {
    for (int q = 0; q < r.n_points; ++q) {
      double g[3 * N], n[N];
      k.shape_gradients(r.xi + 3 * q, g);
      k.shape_values(r.xi + 3 * q, n);
      Grad G;
      for (int a = 0; a < N; ++a)
        for (int j = 0; j < 3; ++j) G(a, j) = g[3 * a + j];
      dN.push_back(G);
      w.push_back(r.w[q]);
      if (Nv) Nv->push_back(Eigen::Map<Eigen::Matrix<double, N, 1>>(n));
    }
  }
  std::vector<Grad> dN_k_, dN_m_;
  std::vector<Eigen::Matrix<double, N, 1>> N_m_;
  std::vector<double> w_k_, w_m_;
};

}  // namespace roadvib::fem::test
