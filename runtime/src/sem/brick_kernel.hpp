// The spectral-element brick kernel: internal force of one axis-aligned hexahedron of order N by sum
// factorisation (Komatitsch and Tromp 1999, eqs. 39-45; Deville, Fischer and Mund, High-Order Methods for
// Incompressible Fluid Flow, 2002, section 4.5). Cost per element ~ 18 (N+1)^4 multiply-adds.
// Local layout: u[c][i + P (j + P k)], i along x, c the component.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "roadvib/sem/gll.hpp"

namespace roadvib::sem::detail {

template <int N>
struct BrickKernel {
  static constexpr int P = N + 1, Q = P * P * P;
  double D[P][P];   // D[i][m] = l_m'(x_i)
  double w3[Q];     // w_i w_j w_k

  /// D and w3 of the GLL rule of order N.
  void set_tables(const Gll& gll) {
    for (int i = 0; i < P; ++i)
      for (int m = 0; m < P; ++m) D[i][m] = gll.D[i][m];
    for (int k = 0; k < P; ++k)
      for (int j = 0; j < P; ++j)
        for (int i = 0; i < P; ++i) w3[i + P * (j + P * k)] = gll.w[i] * gll.w[j] * gll.w[k];
  }

  using MatP = Eigen::Matrix<double, P, P>;
  using MatX = Eigen::Matrix<double, P, 3 * P * P>;
  using MatZ = Eigen::Matrix<double, P * P, P>;

  /// The derivatives of the three components at the GLL points, g_d[c][q] = d u_c / d x_d, for an element of
  /// derivative scales (sx, sy, sz) = 2 / (hx, hy, hz). The three passes as small fixed-size matrix products
  /// (Eigen, column-major, i fastest):
  ///   d/dx: G = D U over the P x (3 P^2) matrix of all components;
  ///   d/dy: per (component, k) slab, G = U D^T over the P x P matrix;
  ///   d/dz: per component, G = U D^T over the P^2 x P matrix.
  [[gnu::always_inline]] void gradient(const double (&ue)[3][Q], double (&gx)[3][Q], double (&gy)[3][Q], double (&gz)[3][Q], double sx,
                double sy, double sz) const {
    const Eigen::Map<const MatP> Dm(&D[0][0]);  // Dm(m, i) = D[i][m] (row-major storage read column-major)
    const MatP Dt = Dm;                           // Dt(m, i) = D[i][m]
    const MatP Dr = Dm.transpose();               // Dr(i, m) = D[i][m]
    Eigen::Map<MatX>(&gx[0][0]).noalias() = (sx * Dr) * Eigen::Map<const MatX>(&ue[0][0]);
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < P; ++k)
        Eigen::Map<MatP>(&gy[c][P * P * k]).noalias() = Eigen::Map<const MatP>(&ue[c][P * P * k]) * (sy * Dt);
      Eigen::Map<MatZ>(&gz[c][0]).noalias() = Eigen::Map<const MatZ>(&ue[c][0]) * (sz * Dt);
    }
  }

  /// The transposed products: f_c[a] = sum_i' D[i'][i_a] tx_c[i', j_a, k_a] + (the same along j and k), for
  /// fluxes t_d[c] that already carry the weights and the derivative scale of direction d.
  [[gnu::always_inline]] void divergence(const double (&tx)[3][Q], const double (&ty)[3][Q], const double (&tz)[3][Q],
                  double (&fe)[3][Q]) const {
    const Eigen::Map<const MatP> Dm(&D[0][0]);
    const MatP Dr = Dm.transpose();
    Eigen::Map<MatX>(&fe[0][0]).noalias() = Dm * Eigen::Map<const MatX>(&tx[0][0]);
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < P; ++k)
        Eigen::Map<MatP>(&fe[c][P * P * k]).noalias() += Eigen::Map<const MatP>(&ty[c][P * P * k]) * Dr;
      Eigen::Map<MatZ>(&fe[c][0]).noalias() += Eigen::Map<const MatZ>(&tz[c][0]) * Dr;
    }
  }

  /// ue[c][q] = u + b v at the nodes of the element whose first node is (x0, y0, z0) on a grid of nxn x nyn
  /// nodes per level (v is not read when b == 0).
  [[gnu::always_inline]] static void gather(std::size_t nxn, std::size_t nyn, std::size_t x0, std::size_t y0,
                                            std::size_t z0, const double* u, const double* v, double b,
                                            double (&ue)[3][Q]) {
    for (int c3 = 0; c3 < P; ++c3)
      for (int b2 = 0; b2 < P; ++b2) {
        const std::size_t base = x0 + nxn * ((y0 + std::size_t(b2)) + nyn * (z0 + std::size_t(c3)));
        const int q0 = P * (b2 + P * c3);
        const double* up = u + 3 * base;
        if (b != 0) {
          const double* vp = v + 3 * base;
          for (int a = 0; a < P; ++a)
            for (int c = 0; c < 3; ++c) ue[c][q0 + a] = up[3 * a + c] + b * vp[3 * a + c];
        } else {
          for (int a = 0; a < P; ++a)
            for (int c = 0; c < 3; ++c) ue[c][q0 + a] = up[3 * a + c];
        }
      }
  }

  /// f -= fe at the element's nodes (the layout of gather).
  [[gnu::always_inline]] static void scatter_subtract(std::size_t nxn, std::size_t nyn, std::size_t x0, std::size_t y0,
                                                      std::size_t z0, const double (&fe)[3][Q], double* f) {
    for (int c3 = 0; c3 < P; ++c3)
      for (int b2 = 0; b2 < P; ++b2) {
        const std::size_t base = x0 + nxn * ((y0 + std::size_t(b2)) + nyn * (z0 + std::size_t(c3)));
        const int q0 = P * (b2 + P * c3);
        double* fp = f + 3 * base;
        for (int a = 0; a < P; ++a)
          for (int c = 0; c < 3; ++c) fp[3 * a + c] -= fe[c][q0 + a];
      }
  }

  /// fe = K_e ue for Lame constants lam[k], mu[k] per GLL level k along z (uniform elements pass P equal
  /// values; layered elements carry road layers inside one element), edges (hx, hy, hz).
  void force(const double (&ue)[3][Q], double (&fe)[3][Q], const double* lam_k, const double* mu_k, double hx,
             double hy, double hz) const {
    double gx[3][Q], gy[3][Q], gz[3][Q];
    const double sx = 2 / hx, sy = 2 / hy, sz = 2 / hz;
    gradient(ue, gx, gy, gz, sx, sy, sz);
    // Stress times quadrature weight and the derivative scale of the transposed operator:
    // t_d[c] = (2 / h_d) w |J| sigma_dc, |J| = hx hy hz / 8.
    const double detJ = hx * hy * hz / 8;
    double tx[3][Q], ty[3][Q], tz[3][Q];
    for (int q = 0; q < Q; ++q) {
      const double lam = lam_k[q / (P * P)], mu = mu_k[q / (P * P)];
      const double exx = gx[0][q], eyy = gy[1][q], ezz = gz[2][q];
      const double gxy = gy[0][q] + gx[1][q], gxz = gz[0][q] + gx[2][q], gyz = gz[1][q] + gy[2][q];
      const double tr = lam * (exx + eyy + ezz);
      const double W = w3[q] * detJ;
      const double sxx = tr + 2 * mu * exx, syy = tr + 2 * mu * eyy, szz = tr + 2 * mu * ezz;
      const double sxy = mu * gxy, sxz = mu * gxz, syz = mu * gyz;
      tx[0][q] = W * sx * sxx, tx[1][q] = W * sx * sxy, tx[2][q] = W * sx * sxz;
      ty[0][q] = W * sy * sxy, ty[1][q] = W * sy * syy, ty[2][q] = W * sy * syz;
      tz[0][q] = W * sz * sxz, tz[1][q] = W * sz * syz, tz[2][q] = W * sz * szz;
    }
    divergence(tx, ty, tz, fe);
  }
};

/// fn(Loop<N>(args...)) for the grid's order N (the kernel's orders 1..8); std::invalid_argument naming `who`
/// for any other.
template <template <int> class Loop, class Fn, class... Args>
void with_order(int order, const char* who, Fn&& fn, const Args&... args) {
  switch (order) {
    case 1: return fn(Loop<1>(args...));
    case 2: return fn(Loop<2>(args...));
    case 3: return fn(Loop<3>(args...));
    case 4: return fn(Loop<4>(args...));
    case 5: return fn(Loop<5>(args...));
    case 6: return fn(Loop<6>(args...));
    case 7: return fn(Loop<7>(args...));
    case 8: return fn(Loop<8>(args...));
    default: throw std::invalid_argument(std::string(who) + ": order must be 1..8");
  }
}

}  // namespace roadvib::sem::detail
