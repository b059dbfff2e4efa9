// Element-kernel benchmark (not run by CTest): ns per element matrix of the generated kernels
// (roadvib_element_kernels, unrolled CSE code) against the hand-written Eigen loop over the same rules
// (tests/element_kernels/loop_kernels.hpp), on a distorted element of each volume shape.
// Usage: bench_element_kernels [repetitions_per_shape]   (default 200000 / n_nodes^2 scaled)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "loop_kernels.hpp"
#include "roadvib/fem/element_kernel.hpp"

namespace {

using namespace roadvib::fem;
using Clock = std::chrono::steady_clock;

volatile double g_sink = 0;

std::vector<double> element(const ElementKernel& k) {
  std::vector<double> X;
  for (int a = 0; a < k.n_nodes; ++a) {
    const double* p = k.nodes_xi + 3 * a;
    const double x = 1.3 * p[0] + 0.2 * p[1] - 0.1 * p[2], y = 0.1 * p[0] + 0.9 * p[1] + 0.3 * p[2],
                 z = -0.2 * p[0] + 0.2 * p[1] + 1.1 * p[2];
    X.insert(X.end(), {x + 0.05 * y * y, y + 0.04 * z * z, z + 0.03 * x * y});
  }
  return X;
}

template <class F>
double ns_per_call(int reps, F&& f) {
  f();  // warm-up
  const auto t0 = Clock::now();
  for (int r = 0; r < reps; ++r) f();
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / reps;
}

template <int N>
void bench(Shape s, int scale) {
  const ElementKernel& k = element_kernel(s);
  const test::LoopKernel<N> loop(k);
  auto X = element(k);
  std::vector<double> out(static_cast<std::size_t>(9 * N * N));
  const int reps = std::max(200, scale / (N * N));
  auto touch = [&] { g_sink = g_sink + out[static_cast<std::size_t>(N)]; X[0] += 1e-12; };
  const double kg = ns_per_call(reps, [&] { k.stiffness(X.data(), 2e8, 1e8, out.data()); touch(); });
  const double kl = ns_per_call(reps, [&] { loop.stiffness(X.data(), 2e8, 1e8, out.data()); touch(); });
  const double mg = ns_per_call(reps, [&] { k.mass(X.data(), 1900.0, out.data()); touch(); });
  const double ml = ns_per_call(reps, [&] { loop.mass(X.data(), 1900.0, out.data()); touch(); });
  std::printf("%-8s %3d nodes %2d+%2d points  stiffness: generated %9.1f ns, Eigen loop %9.1f ns (x%.2f)   "
              "mass: generated %8.1f ns, Eigen loop %8.1f ns (x%.2f)\n",
              k.name, N, k.stiffness_rule.n_points, k.mass_rule.n_points, kg, kl, kl / kg, mg, ml, ml / mg);
}

}  // namespace

int main(int argc, char** argv) {
  const int scale = argc > 1 ? std::atoi(argv[1]) : 20000000;
  std::printf("ns per element matrix (3n x 3n, row-major), one core; ratio = Eigen loop / generated\n");
  bench<4>(Shape::tet4, scale);
  bench<10>(Shape::tet10, scale);
  bench<6>(Shape::wedge6, scale);
  bench<15>(Shape::wedge15, scale);
  bench<8>(Shape::hex8, scale);
  return 0;
}
