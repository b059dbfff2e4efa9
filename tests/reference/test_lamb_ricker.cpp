// Ricker-source Lamb responses (the FEM comparison traces): converged quadrature, Pekeris and Kausel
// agree at nu = 1/4, velocity is the derivative of displacement, quasi-static limit (Boussinesq times
// F(t)), return to rest after the pulse, relative L2 error helper.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lamb_ricker.hpp"
#include "../support/input_errors.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/reference/lamb.hpp"

namespace {

using namespace roadvib::reference;
constexpr double kPi = std::numbers::pi;
const HalfSpace kSoil{150.0, 300.0, 1900.0};  // the Lamb benchmark's soil: nu = 1/3
constexpr double kF0 = 15.0, kT0 = 0.1, kForce = 1e3;

std::vector<double> times(double t_end, int n) {
  std::vector<double> t(n + 1);
  for (int i = 0; i <= n; ++i) t[i] = t_end * i / n;
  return t;
}

double peak(const std::vector<std::array<double, 2>>& v, int c) {
  double p = 0.0;
  for (const auto& x : v) p = std::max(p, std::abs(x[c]));
  return p;
}

double max_diff(const std::vector<std::array<double, 2>>& a, const std::vector<std::array<double, 2>>& b,
                int c) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i][c] - b[i][c]));
  return d;
}

// Every quadrature parameter refined (Gauss points x2, panels x2, deeper and finer grading): the
// default result moves by less than 1e-10 of the peak, i.e. it is converged well beyond 1e-6.
TEST(LambRicker, QuadratureConverged) {
  const auto t = times(0.35, 350);
  const detail::ConvolutionResolution fine{24, 16, 20, 0.1};
  for (double r : {8.0, 24.0}) {
    for (auto q : {detail::Quantity::velocity, detail::Quantity::displacement}) {
      const auto def = detail::ricker_response(kSoil, r, kF0, kT0, kForce, t, StepModel::kausel, q);
      const auto ref =
          detail::ricker_response(kSoil, r, kF0, kT0, kForce, t, StepModel::kausel, q, fine);
      for (int c = 0; c < 2; ++c) EXPECT_LT(max_diff(def, ref, c), 1e-10 * peak(ref, c)) << "r = " << r;
    }
  }
}

// Pekeris and Kausel step responses, convolved with the same source, nu = 1/4.
TEST(LambRicker, PekerisAndKauselAgreeQuarter) {
  const HalfSpace hs{150.0, 150.0 * std::sqrt(3.0), 1900.0};
  const auto t = times(0.35, 350);
  for (double r : {8.0, 16.0, 24.0}) {
    const auto k = lamb_ricker_velocity(hs, r, kF0, kT0, kForce, t);
    const auto p = lamb_ricker_velocity(hs, r, kF0, kT0, kForce, t, StepModel::pekeris);
    EXPECT_LT(max_diff(k, p, 0), 1e-10 * peak(k, 0)) << "r = " << r;
  }
}

// v = du/dt: fourth-order central difference of the displacement (step 1e-3 / f0, truncation ~1e-11).
TEST(LambRicker, VelocityIsDerivativeOfDisplacement) {
  const double h = 1e-3 / kF0;
  for (double r : {8.0, 24.0}) {
    std::vector<double> t;
    const auto grid = times(0.35, 70);
    for (double tc : grid)
      for (int k = -2; k <= 2; ++k) t.push_back(tc + k * h);
    const auto u = lamb_ricker_displacement(kSoil, r, kF0, kT0, kForce, t);
    const auto v = lamb_ricker_velocity(kSoil, r, kF0, kT0, kForce, t);
    for (int c = 0; c < 2; ++c) {
      const double vpeak = peak(v, c);
      for (std::size_t j = 0; j < grid.size(); ++j) {
        const std::size_t b = 5 * j;
        const double fd = (-u[b + 4][c] + 8.0 * u[b + 3][c] - 8.0 * u[b + 1][c] + u[b][c]) / (12.0 * h);
        EXPECT_NEAR(v[b + 2][c], fd, 1e-8 * vpeak) << "r = " << r << " t = " << grid[j] << " c = " << c;
      }
    }
  }
}

// Wavelength much longer than the distance: the response tends to the quasi-static one,
// u = -G_static F(t) (Boussinesq; the force points down, so the surface moves down and inwards). The
// deviation is at most first order in f0 tR (|F'| <= 6 f0 F0): below 12 f0 tR of G_static F0.
TEST(LambRicker, QuasiStaticLimit) {
  const double f0 = 1.0, t0 = 1.5, nu = 1.0 / 3.0, mu = 1900.0 * 150.0 * 150.0;
  const auto t = times(3.0, 300);
  double deviation[2][2] = {};
  const double distances[2] = {0.15, 0.015};  // cs / (f0 r) = 1000 and 10000
  for (int k = 0; k < 2; ++k) {
    const double r = distances[k];
    const auto u = lamb_ricker_displacement(kSoil, r, f0, t0, kForce, t);
    const double g[2] = {(1.0 - nu) / (2.0 * kPi * mu * r), (1.0 - 2.0 * nu) / (4.0 * kPi * mu * r)};
    const double bound = 12.0 * f0 * lamb_arrivals(kSoil, r).rayleigh_s;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double a = kPi * kPi * f0 * f0 * (t[i] - t0) * (t[i] - t0);
      const double force = kForce * (1.0 - 2.0 * a) * std::exp(-a);
      for (int c = 0; c < 2; ++c) {
        const double dev = std::abs(u[i][c] + g[c] * force) / (g[c] * kForce);
        EXPECT_LT(dev, bound) << "r = " << r << " t = " << t[i] << " c = " << c;
        deviation[k][c] = std::max(deviation[k][c], dev);
      }
    }
  }
  // Vertical: first order (the O(omega) radiation-damping term), ratio 10. Radial: faster (ratio 71
  // measured, second order up to a logarithm) since the O(omega) term of the low-frequency Green's
  // function is a rigid translation along the force, with no radial part.
  EXPECT_NEAR(deviation[0][0] / deviation[1][0], 10.0, 1.0);
  EXPECT_GT(deviation[0][1] / deviation[1][1], 30.0);
}

// The Ricker has zero mean and vanishes after the pulse: once the pulse has passed the receiver
// (t > tR + t0 + 2.2/f0) the vertical displacement is back to zero (the step response is constant
// after tR) and the radial one nearly so (its step response still relaxes like 1/t^2).
TEST(LambRicker, ReturnsToRestAfterPulse) {
  const double r = 16.0;
  const LambArrivals arr = lamb_arrivals(kSoil, r);
  const double t_after = arr.rayleigh_s + kT0 + 2.2 / kF0;
  const auto all = lamb_ricker_displacement(kSoil, r, kF0, kT0, kForce, times(t_after, 400));
  const auto late = lamb_ricker_displacement(kSoil, r, kF0, kT0, kForce, {t_after, t_after + 0.1});
  for (const auto& x : late) {
    EXPECT_LT(std::abs(x[0]), 1e-12 * peak(all, 0));
    EXPECT_LT(std::abs(x[1]), 1e-3 * peak(all, 1));
  }
  // And nothing before the P wave reaches the receiver at t0 - 2.2/f0 + tP.
  const auto early = lamb_ricker_velocity(kSoil, r, kF0, kT0, kForce, {arr.p_s + kT0 - 2.2 / kF0});
  EXPECT_EQ(early[0][0], 0.0);
  EXPECT_EQ(early[0][1], 0.0);
}

// Dimensional analysis: the response depends on r f0 / cs only (at equal t f0), scaling as F / (mu r).
TEST(LambRicker, ScalesWithDistanceOverWavelength) {
  const auto t = times(0.35, 70);
  std::vector<double> t2(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) t2[i] = 2.0 * t[i];
  const auto a = lamb_ricker_displacement(kSoil, 8.0, kF0, kT0, kForce, t);
  const auto b = lamb_ricker_displacement(kSoil, 16.0, kF0 / 2.0, 2.0 * kT0, kForce, t2);
  for (std::size_t i = 0; i < t.size(); ++i)
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(a[i][c], 2.0 * b[i][c], 1e-10 * peak(a, c));
}

TEST(LambRicker, RelativeL2Error) {
  const auto t = times(1.0, 100);
  std::vector<double> ref(t.size()), num(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    ref[i] = std::sin(7.0 * t[i]);
    num[i] = (t[i] < 0.5 ? 1.03 : 1.5) * ref[i];
  }
  EXPECT_NEAR(relative_l2_error(t, num, ref, 0.0, 0.499), 0.03, 1e-12);
  EXPECT_GT(relative_l2_error(t, num, ref, 0.0, 1.0), 0.1);
}

TEST(LambRicker, BadInputNamesItem) {
  using roadvib::test::item_of;
  const std::vector<double> t{0.1, 0.2};
  EXPECT_EQ(item_of([&] { lamb_ricker_velocity(kSoil, 8.0, 0.0, kT0, kForce, t); }), "f0_hz");
  EXPECT_EQ(item_of([&] { lamb_ricker_velocity(kSoil, -8.0, kF0, kT0, kForce, t); }), "r_m");
  EXPECT_EQ(item_of([&] { lamb_ricker_velocity({150.0, 200.0, 1900.0}, 8.0, kF0, kT0, kForce, t); }),
            "cp_m_s");
  EXPECT_EQ(item_of([&] { lamb_ricker_velocity(kSoil, 8.0, kF0, kT0, kForce, t, StepModel::pekeris); }),
            "cp_m_s");  // Pekeris needs nu = 1/4
  EXPECT_EQ(item_of([&] { relative_l2_error(t, {1.0}, {1.0, 2.0}, 0.0, 1.0); }), "numerical");
  EXPECT_EQ(item_of([&] { relative_l2_error(t, {1.0, 2.0}, {1.0, 2.0}, 0.5, 0.6); }), "t_begin_s");
  EXPECT_EQ(item_of([&] { relative_l2_error(t, {1.0, 2.0}, {0.0, 0.0}, 0.0, 1.0); }), "reference");
}

}  // namespace
