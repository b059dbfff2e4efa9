// Explicit central difference with stiffness-proportional damping C = beta K: wall time of the lagged
// scheme (a) at its reduced limit 2/omega (sqrt(1 + xi^2) - xi) against the Chebyshev-implicit scheme (b)
// at ~0.9 x the undamped limit, on a 3D scalar spring lattice (7-point stencil, 24^3 DOFs) with a thin stiff
// top layer that sets omega_max (as the asphalt does over the soil), beta from 5 % damping at the
// load's frequency, under a Ricker point load resolved in the soft bulk, and each one's relative L2 error of a receiver's displacement against a
// reference run (lagged scheme at a quarter of the smaller step; its first-order damping error is 4x smaller).
// Not run by CTest.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "roadvib/fem/central_difference.hpp"

using namespace roadvib::fem;

namespace {
// n^3 scalar spring lattice fixed beyond its border; bonds touching the top `layer` planes have stiffness
// k_layer (a thin stiff layer, like the asphalt over the soil), the others 1.
SparseMatrix lattice3d(int n, int layer, double k_layer) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [&](int i, int j, int k) { return (k * n + j) * n + i; };
  auto bond = [&](int a, int b, bool stiff) {
    const double k = stiff ? k_layer : 1.0;
    t.emplace_back(a, a, k);
    if (b >= 0) t.emplace_back(b, b, k), t.emplace_back(a, b, -k), t.emplace_back(b, a, -k);
  };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = id(i, j, k);
        const bool top = k >= n - layer;
        bond(a, i + 1 < n ? id(i + 1, j, k) : -1, top);
        bond(a, j + 1 < n ? id(i, j + 1, k) : -1, top);
        bond(a, k + 1 < n ? id(i, j, k + 1) : -1, top || k + 1 >= n - layer);
        if (i == 0) bond(a, -1, top);
        if (j == 0) bond(a, -1, top);
        if (k == 0) bond(a, -1, top);
      }
  SparseMatrix K(n * n * n, n * n * n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}
}  // namespace

int main() {
  const int n = 24, N = n * n * n, src = (n / 2 * n + n / 2) * n + n / 2, rec = src + 5;
  const Eigen::VectorXd m = Eigen::VectorXd::Ones(N);
  const double w0 = 0.1 * std::sqrt(12.0), f0 = w0 / (2 * M_PI), t0 = 1.2 / f0, T = 4 * t0;  // resolved in the soft bulk
  const double zeta0 = 0.05, beta = 2 * zeta0 / w0;  // damping ratio 5 % at the Ricker's centre frequency
  auto ricker = [&](double t) {
    const double a = M_PI * f0 * (t - t0);
    return (1 - 2 * a * a) * std::exp(-a * a);
  };
  fmt::print("lattice {} DOFs, 2 stiff top planes; C = beta K, zeta = {} at the Ricker omega0 = {:.3f} rad/s, T = {:.1f} s\n",
             N, zeta0, w0, T);
  fmt::print("reference: lagged scheme at min(dt_a, dt_b) / 4; errors are relative L2 of the receiver displacement\n");
  fmt::print("{:>8} {:>7} {:>10} {:>10} {:>6} {:>9} {:>9} {:>8} {:>10} {:>10}\n", "k_layer", "xi_max", "dt_a_s", "dt_b_s",
             "deg_b", "wall_a_s", "wall_b_s", "speedup", "err_a", "err_b");
  for (double k_layer : {1.0, 16.0, 64.0, 256.0}) {
    const SparseMatrix K = lattice3d(n, 2, k_layer), C = beta * K;
    const StableStep st = compute_stable_step(K, C, m);
    // Runs one scheme at dt; returns the receiver displacement on a common grid of 200 times and the wall time.
    auto run = [&](ExplicitDamping d, double dt, double& wall, int& degree) {
      CentralDifferenceOptions o;
      o.damping = d;
      const auto t_start = std::chrono::steady_clock::now();
      CentralDifference cd(K, C, m, Eigen::VectorXd(), dt, o);
      Eigen::VectorXd z = Eigen::VectorXd::Zero(N), f = z;
      cd.initialise(z, z, z);
      const int steps = static_cast<int>(std::ceil(T / dt));
      std::vector<double> u(steps + 1, 0.0), out;
      for (int k = 0; k < steps; ++k) {
        f[src] = ricker(cd.t());
        cd.step(f);
        u[k + 1] = cd.u()[rec];
      }
      wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      degree = cd.chebyshev_degree();
      for (int p = 0; p < 200; ++p) {
        const double x = (p + 0.5) * (T / 200) / dt;
        const int i = std::min(static_cast<int>(x), steps - 1);
        out.push_back(u[i] + (x - i) * (u[i + 1] - u[i]));
      }
      return out;
    };
    auto rel = [](const std::vector<double>& a, const std::vector<double>& ref) {
      double num = 0, den = 0;
      for (size_t p = 0; p < ref.size(); ++p) num += std::pow(a[p] - ref[p], 2), den += ref[p] * ref[p];
      return std::sqrt(num / den);
    };
    const double eps = CentralDifferenceOptions{}.chebyshev_eps;
    const double dt_a = 0.98 * st.dt_lagged_s, dt_b = 0.98 * st.dt_undamped_s * std::sqrt((1 - eps) / (1 + eps));
    double wall_a, wall_b, wall_r;
    int deg_a, deg_b, deg_r;
    const auto ua = run(ExplicitDamping::lagged, dt_a, wall_a, deg_a);
    const auto ub = run(ExplicitDamping::chebyshev, dt_b, wall_b, deg_b);
    const auto ur = run(ExplicitDamping::lagged, std::min(dt_a, dt_b) / 4, wall_r, deg_r);
    fmt::print("{:8.0f} {:7.2f} {:10.4g} {:10.4g} {:6d} {:9.3f} {:9.3f} {:8.2f} {:10.2e} {:10.2e}\n", k_layer, st.xi_max,
               dt_a, dt_b, deg_b,
               wall_a, wall_b, wall_a / wall_b, rel(ua, ur), rel(ub, ur));
  }
  return 0;
}
