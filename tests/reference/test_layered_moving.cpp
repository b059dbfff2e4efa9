// Moving loads on layered soil by superposition (moving_load_velocity): a stationary load reproduces
// the point response (layered_ricker_velocity), and the response is linear in the loads.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "roadvib/reference/lamb.hpp"
#include "roadvib/reference/layered.hpp"

namespace roadvib::reference {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

LayeredHalfSpace soil() {
  return {{{1.5, 130, 260, 1800, 6.366e-4}, {2.5, 180, 360, 1850, 6.366e-4}, {kInf, 250, 500, 1900, 6.366e-4}}};
}

double ricker(double t, double f0, double t0) {
  const double a = std::pow(std::numbers::pi * f0 * (t - t0), 2);
  return (1 - 2 * a) * std::exp(-a);
}

TEST(LayeredMovingLoad, StationaryLoadIsThePointResponse) {
  MovingLoadCase c;
  c.dt_s = 1.0 / 400, c.samples = 161, c.fpass_hz = 75, c.fstop_hz = 100;  // 0.4 s
  MovingPointLoad load;
  std::vector<double> t;
  for (std::size_t k = 0; k < c.samples; ++k) {
    t.push_back(k * c.dt_s);
    load.force_N.push_back(1000 * ricker(t.back(), 15, 0.1));
    load.x_m.push_back(1.0);
  }
  load.y_m = 2.0;
  c.loads = {load};
  c.receivers_m = {{1.0, 10.0}, {-5.0, 2.0}};  // 8 m along +y, 6 m along -x
  const auto v = moving_load_velocity(soil(), c);
  const std::vector<double> r = {8.0, 6.0};
  const auto ref = layered_ricker_velocity(soil(), r, 15, 0.1, 1000, t);
  for (std::size_t q = 0; q < 2; ++q) {
    std::vector<double> z, h, rz, rh;
    for (std::size_t k = 0; k < t.size(); ++k) {
      z.push_back(v[q][k][0]), h.push_back(q == 0 ? v[q][k][2] : -v[q][k][1]);
      rz.push_back(ref[q][k][0]), rh.push_back(ref[q][k][1]);
    }
    const double ez = relative_l2_error(t, z, rz, 0, 0.38), eh = relative_l2_error(t, h, rh, 0, 0.38);
    std::printf("stationary load, r %.0f m: moving-load route vs point response vz %.2e, vr %.2e\n", r[q], ez, eh);
    EXPECT_LT(ez, 1e-4);
    EXPECT_LT(eh, 1e-4);
    // The other horizontal component vanishes (radial motion only).
    for (std::size_t k = 0; k < t.size(); ++k) EXPECT_LT(std::abs(q == 0 ? v[q][k][1] : v[q][k][2]), 1e-12);
  }
}

TEST(LayeredMovingLoad, LinearInTheLoads) {
  MovingLoadCase c;
  c.dt_s = 1.0 / 200, c.samples = 201, c.fpass_hz = 40, c.fstop_hz = 50;  // 1 s, 50 Hz
  MovingPointLoad a, b;
  for (std::size_t k = 0; k < c.samples; ++k) {
    const double t = k * c.dt_s;
    a.force_N.push_back(20e3 * (1 + 0.1 * std::sin(2 * std::numbers::pi * 11 * t)));
    a.x_m.push_back(-10 + 20 * t);
    b.force_N.push_back(15e3 * (1 + 0.2 * std::sin(2 * std::numbers::pi * 7 * t)));
    b.x_m.push_back(-14 + 20 * t);
  }
  a.y_m = 0.9, b.y_m = -0.9;
  c.receivers_m = {{0.0, 8.0}, {3.0, -12.0}};
  c.distance_range_m = {5.0, 25.0};  // one distance grid for all runs
  const auto t0 = std::chrono::steady_clock::now();
  c.loads = {a, b};
  const auto both = moving_load_velocity(soil(), c);
  std::printf("two moving loads, 1 s at 50 Hz, 2 receivers: %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  c.loads = {a};
  const auto only_a = moving_load_velocity(soil(), c);
  c.loads = {b};
  const auto only_b = moving_load_velocity(soil(), c);
  for (auto& f : b.force_N) f *= -2.5;
  c.loads = {b};
  const auto scaled_b = moving_load_velocity(soil(), c);
  double peak = 0, sum_err = 0, scale_err = 0;
  for (std::size_t q = 0; q < 2; ++q)
    for (std::size_t k = 0; k < c.samples; ++k)
      for (int i = 0; i < 3; ++i) {
        peak = std::max(peak, std::abs(both[q][k][i]));
        sum_err = std::max(sum_err, std::abs(both[q][k][i] - only_a[q][k][i] - only_b[q][k][i]));
        scale_err = std::max(scale_err, std::abs(scaled_b[q][k][i] + 2.5 * only_b[q][k][i]));
      }
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(sum_err, 1e-12 * peak);
  EXPECT_LT(scale_err, 1e-12 * peak);
}

}  // namespace
}  // namespace roadvib::reference
