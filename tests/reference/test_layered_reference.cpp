// Layered-soil reference (layered.hpp) checked against the homogeneous closed form of Lamb's problem
// (equal layers and the single half-space), Boussinesq's static limit, reciprocity (symmetric stiffness),
// the scaling identity of uniform stiffness-proportional damping, damping limits, numerical convergence
// in the wavenumber step, highest wavenumber, period and band, and the Gaussian load against point forces
// summed over its area.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "layered_internal.hpp"
#include "quadrature.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/reference/lamb.hpp"
#include "roadvib/reference/layered.hpp"

namespace roadvib::reference {
namespace {

using cplx = std::complex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCs = 150, kCp = 300, kRho = 1800, kF0 = 15, kT0 = 0.1, kForce = 1000;
const std::vector<double> kR = {4, 8, 12, 16, 20, 24};

std::vector<double> times(double dt, double t_end) {
  std::vector<double> t;
  for (int k = 0; k * dt <= t_end + 1e-12; ++k) t.push_back(k * dt);
  return t;
}

LayeredHalfSpace three_layers(double beta) {
  return {{{1.5, 130, 260, 1800, beta}, {2.5, 180, 360, 1850, beta}, {kInf, 250, 500, 1900, beta}}};
}

std::vector<double> component(const std::vector<std::array<double, 2>>& v, int c) {
  std::vector<double> out;
  for (const auto& x : v) out.push_back(x[c]);
  return out;
}

// Worst relative L2 difference of vz and vr over [0, t_end] at one distance.
double worst(const std::vector<double>& t, const std::vector<std::array<double, 2>>& a,
             const std::vector<std::array<double, 2>>& b, double t_end) {
  return std::max(relative_l2_error(t, component(a, 0), component(b, 0), 0, t_end),
                  relative_l2_error(t, component(a, 1), component(b, 1), 0, t_end));
}

TEST(LayeredStiffness, SymmetricByReciprocity) {
  // Betti's reciprocity makes the stiffness of the J1/J0 Hankel amplitudes symmetric.
  for (double k : {0.0, 0.3, 2.0, 40.0})
    for (cplx w : {cplx(60.0, -3.0), cplx(300.0, -0.5)}) {
      const SoilLayer layer{2.0, 150, 300, 1800, 6e-4};
      const detail::Mat4c K = detail::layer_stiffness(layer, k, w);
      EXPECT_LT((K - K.transpose()).norm(), 1e-10 * K.norm()) << "k " << k;
      const detail::Mat2c H = detail::halfspace_stiffness(layer, k, w);
      EXPECT_LT(std::abs(H(0, 1) - H(1, 0)), 1e-10 * H.norm()) << "k " << k;
    }
}

TEST(LayeredStiffness, StaticLimitIsBoussinesq) {
  // k F -> (1 - nu) / mu, -(1 - 2 nu) / (2 mu) of the top layer (Johnson 1985, eq. 3.17), damped moduli.
  const auto m = three_layers(6e-4);
  const cplx w(2.0, -0.1);
  const auto A = detail::static_asymptote(m.layers[0], w);
  const double nu = (260.0 * 260 - 2 * 130.0 * 130) / (2 * (260.0 * 260 - 130.0 * 130));
  const cplx mu = 1800.0 * 130 * 130 * (1.0 + cplx(0, 1) * w * 6e-4);
  EXPECT_LT(std::abs(A[0] - (1 - nu) / mu), 1e-15 * std::abs(A[0]));
  for (double k : {10.0, 100.0}) {
    const auto F = surface_flexibility(m, k, w);
    std::printf("k %5.0f /m: k F_zz / A_z - 1 = %.2e, k F_rz / A_r - 1 = %.2e\n", k, std::abs(k * F[3] / A[0] - 1.0),
                std::abs(k * F[1] / A[1] - 1.0));
    EXPECT_LT(std::abs(k * F[3] / A[0] - 1.0), 1e-5);
    EXPECT_LT(std::abs(k * F[1] / A[1] - 1.0), 1e-5);
    // Reciprocity F_rz = F_zr; digits are lost like (k / k_s)^2 where the P and S solutions become parallel.
    EXPECT_LT(std::abs(F[1] - F[2]), 1e-6 * std::abs(F[3]));
  }
}

TEST(LayeredStiffness, EqualLayersAndThickLayerAreTheHalfSpace) {
  const SoilLayer a{1.0, 150, 300, 1800, 3e-4}, b{1.0, 250, 500, 1900, 3e-4};
  const LayeredHalfSpace hs{{a}}, equal{{{1.5, 150, 300, 1800, 3e-4}, {0.7, 150, 300, 1800, 3e-4}, a}};
  // A 1 km layer over another material: exp(-nu h) underflows to 0, no overflow, the half-space of a.
  const LayeredHalfSpace thick{{{1000.0, 150, 300, 1800, 3e-4}, b}};
  for (double k : {0.0, 0.2, 1.0, 7.0, 200.0}) {
    const cplx w(150.0, -4.0);
    const auto f = surface_flexibility(hs, k, w), g = surface_flexibility(equal, k, w),
               h = surface_flexibility(thick, k, w);
    for (int i = 0; i < 4; ++i) {
      EXPECT_LT(std::abs(f[i] - g[i]), 1e-9 * std::abs(f[3])) << "k " << k;
      EXPECT_LT(std::abs(f[i] - h[i]), 1e-9 * std::abs(f[3])) << "k " << k;
    }
  }
}

// The key check: equal layers and the single half-space against Lamb's closed form (Kausel 2013).
TEST(LayeredRicker, EqualLayersReproduceLambClosedForm) {
  const auto t = times(2.5e-4, 0.4);
  const LayeredHalfSpace one{{{kInf, kCs, kCp, kRho, 0}}};
  const LayeredHalfSpace four{{{1.5, kCs, kCp, kRho, 0}, {2.5, kCs, kCp, kRho, 0}, {3.0, kCs, kCp, kRho, 0},
                               {kInf, kCs, kCp, kRho, 0}}};
  const auto s = resolved_settings(one, kR, kF0, t);
  std::printf("settings: T %.3g s, eta T %.3g, dk %.4g /m, kmax %.4g /m, fmax %.4g Hz\n", s.period_s,
              s.decay_per_period, s.dk_per_m, s.kmax_per_m, s.fmax_hz);
  for (const auto* m : {&one, &four}) {
    const auto v = layered_ricker_velocity(*m, kR, kF0, kT0, kForce, t);
    for (std::size_t i = 0; i < kR.size(); ++i) {
      const auto ref = lamb_ricker_velocity({kCs, kCp, kRho}, kR[i], kF0, kT0, kForce, t);
      const double ez = relative_l2_error(t, component(v[i], 0), component(ref, 0), 0, 0.38);
      const double er = relative_l2_error(t, component(v[i], 1), component(ref, 1), 0, 0.38);
      std::printf("%zu layer(s), r %4.1f m: rel. L2 vs closed form (0-0.38 s) vz %.2e, vr %.2e\n", m->layers.size(),
                  kR[i], ez, er);
      EXPECT_LT(ez, 1e-4);
      EXPECT_LT(er, 1e-4);
    }
  }
}

TEST(LayeredRicker, PoissonQuarterAndDisplacementMatchClosedForm) {
  // Another Poisson ratio (1/4, Pekeris) and the displacement route.
  const auto t = times(5e-4, 0.3);
  const double cs = 200, cp = 200 * std::sqrt(3.0), rho = 2000;
  const LayeredHalfSpace two{{{2.0, cs, cp, rho, 0}, {kInf, cs, cp, rho, 0}}};
  const std::vector<double> r = {5, 15};
  const auto u = layered_ricker_displacement(two, r, 20, 0.075, kForce, t);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto ref = lamb_ricker_displacement({cs, cp, rho}, r[i], 20, 0.075, kForce, t);
    const double e = worst(t, u[i], ref, 0.28);
    std::printf("nu 1/4, r %4.1f m: displacement rel. L2 vs closed form %.2e\n", r[i], e);
    EXPECT_LT(e, 1e-4);
  }
}

TEST(LayeredRicker, NumericalParametersConverged) {
  // Three different layers, damped and elastic; each parameter refined in turn changes the traces by less
  // than 1e-4.
  for (const double beta : {6.366e-4, 0.0}) {
    const auto m = three_layers(beta);
    const auto t = times(5e-4, 0.4);
    const auto s = resolved_settings(m, kR, kF0, t);
    const auto base = layered_ricker_velocity(m, kR, kF0, kT0, kForce, t, s);
    const char* names[] = {"dk / 2", "kmax x 2", "period x 1.5", "eta T 12", "fmax 6 f0"};
    for (int v = 0; v < 5; ++v) {
      LayeredSettings q = s;
      if (v == 0) q.dk_per_m /= 2;
      if (v == 1) q.kmax_per_m *= 2;
      if (v == 2) q.period_s *= 1.5, q.dk_per_m = 0;
      if (v == 3) q.decay_per_period = 12;
      if (v == 4) q.fmax_hz = 6 * kF0;
      const auto fine = layered_ricker_velocity(m, kR, kF0, kT0, kForce, t, q);
      double e = 0;
      for (std::size_t i = 0; i < kR.size(); ++i) e = std::max(e, worst(t, base[i], fine[i], 0.38));
      std::printf("3 %s layers, %-12s: worst change over 4-24 m %.2e\n", beta > 0 ? "damped" : "elastic", names[v], e);
      EXPECT_LT(e, 1e-4) << names[v] << (beta > 0 ? ", damped" : ", elastic");
    }
  }
}

TEST(LayeredDamping, UniformDampingIsAComplexFrequencyScaling) {
  // Moduli scaled by c = 1 + i w beta in every layer <=> speeds by sqrt(c): G_beta(r, w) = G_0(r, w / sqrt(c)) / c.
  const double beta = 1e-3;
  const cplx w(2 * 3.141592653589793 * 20, -5.0), c = 1.0 + cplx(0, 1) * w * beta;
  const std::vector<double> r = {3, 9, 20};
  const auto d = surface_green(three_layers(beta), r, w, 0.004, 40);
  const auto e = surface_green(three_layers(0), r, w / std::sqrt(c), 0.004, 40);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double ez = std::abs(d[i].uz - e[i].uz / c) / std::abs(d[i].uz);
    const double er = std::abs(d[i].ur - e[i].ur / c) / std::abs(d[i].ur);
    std::printf("scaling identity r %4.1f m: uz %.2e, ur %.2e\n", r[i], ez, er);
    EXPECT_LT(ez, 1e-6);
    EXPECT_LT(er, 1e-6);
  }
}

TEST(LayeredGaussianLoad, EqualsPointForcesSummedOverItsArea) {
  // u_gauss(r) = int p(rho) u_point(|x_r - rho|) dA with p = exp(-rho^2 / a^2) / (pi a^2): polar quadrature
  // (Gauss-Legendre on 0..5a, where exp(-25) ends it; trapezoid in theta, spectrally accurate for a periodic
  // integrand) over the point-force Green's function, against the Gaussian's own wavenumber sum. The point
  // force's sum, cut at k_max = 40 /m, errs by a few 1e-6 (the Gaussian's, cut by exp(-k^2 a^2 / 4), does
  // not): that is the level of the check. Keeping A / r instead of the closed form errs by 3e-3 in uz.
  const double a = 0.6, beta = 6e-4, r = 6;
  const cplx w(2 * 3.141592653589793 * 25, -4.0);
  const auto& gl = detail::gauss_legendre(16);
  const int n_theta = 32;
  std::vector<double> dist;
  std::vector<std::array<double, 3>> nodes;  // rho, theta, weight
  for (std::size_t q = 0; q < gl.x.size(); ++q) {
    const double rho = 2.5 * a * (gl.x[q] + 1), wr = 2.5 * a * gl.w[q];
    for (int j = 0; j < n_theta; ++j) {
      const double th = 2 * 3.141592653589793 * j / n_theta;
      nodes.push_back({rho, th, wr * (2 * 3.141592653589793 / n_theta) * rho * std::exp(-rho * rho / (a * a)) /
                                    (3.141592653589793 * a * a)});
      dist.push_back(std::hypot(r - rho * std::cos(th), rho * std::sin(th)));
    }
  }
  const auto point = surface_green(three_layers(beta), dist, w, 0.004, 40);
  const auto gauss = surface_green(three_layers(beta), {r}, w, 0.004, 40, a);
  const auto centre = surface_green(three_layers(beta), {r}, w, 0.004, 40);
  cplx uz = 0, ur = 0;
  for (std::size_t q = 0; q < nodes.size(); ++q) {
    const auto& [rho, th, wt] = nodes[q];
    uz += wt * point[q].uz, ur += wt * point[q].ur * (r - rho * std::cos(th)) / dist[q];
  }
  const double ez = std::abs(gauss[0].uz - uz) / std::abs(uz), er = std::abs(gauss[0].ur - ur) / std::abs(ur);
  // The spread matters (it is not the point force again): the load is 0.4 shear wavelengths wide.
  const double spread = std::abs(centre[0].uz - uz) / std::abs(uz);
  std::printf("Gaussian load (a = %.1f m) at r = %.0f m: uz %.2e, ur %.2e against the summed point forces; the point "
              "force differs by %.2e\n",
              a, r, ez, er, spread);
  EXPECT_LT(ez, 1e-5);
  EXPECT_LT(er, 1e-5);
  EXPECT_GT(spread, 1e-2);
}

TEST(LayeredDamping, PeaksDecreaseWithBetaAndTheLimitIsElastic) {
  const auto t = times(5e-4, 0.4);
  const std::vector<double> betas = {0, 1e-9, 1e-8, 2e-4, 6.366e-4, 1.5e-3};
  std::vector<std::vector<std::vector<std::array<double, 2>>>> runs;
  for (double b : betas) runs.push_back(layered_ricker_velocity(three_layers(b), kR, kF0, kT0, kForce, t));
  for (std::size_t i = 0; i < kR.size(); ++i) {
    // beta -> 0: the change is linear in beta and vanishes with it.
    const double d9 = worst(t, runs[1][i], runs[0][i], 0.38), d8 = worst(t, runs[2][i], runs[0][i], 0.38);
    std::printf("r %4.1f m: change for beta 1e-9 s %.2e, 1e-8 s %.2e\n", kR[i], d9, d8);
    EXPECT_LT(d9, 1e-5);
    EXPECT_NEAR(d8 / d9, 10.0, 1.0);
    double last = std::numeric_limits<double>::infinity();
    std::printf("r %4.1f m: peak |vz| (um/s) for beta", kR[i]);
    for (std::size_t b = 0; b < betas.size(); ++b) {
      double peak = 0;
      for (const auto& x : runs[b][i]) peak = std::max(peak, std::abs(x[0]));
      std::printf(" %.3g: %.4g", betas[b], 1e6 * peak);
      if (b != 1 && b != 2) {
        EXPECT_LT(peak, last) << "r " << kR[i] << " beta " << betas[b];
        last = peak;
      }
    }
    std::printf("\n");
  }
  // Relative loss grows with distance (attenuation accumulates along the path).
  auto loss = [&](std::size_t i) {
    double p0 = 0, p1 = 0;
    for (const auto& x : runs[0][i]) p0 = std::max(p0, std::abs(x[0]));
    for (const auto& x : runs[5][i]) p1 = std::max(p1, std::abs(x[0]));
    return 1 - p1 / p0;
  };
  for (std::size_t i = 1; i < kR.size(); ++i) EXPECT_GT(loss(i), loss(i - 1)) << "r " << kR[i];
}

TEST(LayeredReference, BadInputNamesTheLayer) {
  auto m = three_layers(0);
  m.layers[1].cp_m_s = 200;
  try {
    validate(m);
    FAIL() << "accepted cp < sqrt(2) cs";
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "layer 2");
  }
  m = three_layers(-1e-3);
  EXPECT_THROW(validate(m), InputError);
  m = three_layers(0);
  m.layers[0].thickness_m = 0;
  EXPECT_THROW(validate(m), InputError);
  EXPECT_THROW(surface_green(three_layers(0), {0.0}, {10.0, -1.0}, 0.01, 10), InputError);
}

}  // namespace
}  // namespace roadvib::reference
