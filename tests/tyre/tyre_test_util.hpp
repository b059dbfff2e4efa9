// Shared helpers of the tyre tests: reference truck tyre data and a finite-difference Jacobian check.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "roadvib/road/profiles.hpp"
#include "roadvib/tyre/tyre_model.hpp"

namespace tyretest {

// Front tyre of the reference truck, per axle (the validation case's representative data): 2000 kN/m,
// 2 kN s/m, R0 0.5 m.
inline roadvib::tyre::TyreParams front_tyre() {
  roadvib::tyre::TyreParams p;
  p.k_N_m = 2.0e6;
  p.c_N_s_m = 2.0e3;
  p.R0_m = 0.5;
  return p;
}

// Central differences of evaluate() against dF_dpos / dF_dvel. Tolerance: rel of the entry's scale
// (the largest entry of the row times its step) plus a floor.
inline void expect_jacobian_matches_fd(const roadvib::tyre::TyreModel& m, double x, double z, double vx,
                                       double vz, double rel = 1e-5, const std::string& where = {}) {
  const auto f0 = m.evaluate(x, z, vx, vz);
  ASSERT_TRUE(f0.in_contact) << where;
  const double hp = 1e-7, hv = 1e-5;
  const double s[4] = {hp, hp, hv, hv};
  static const char* const names[4] = {"x", "z", "vx", "vz"};
  for (int j = 0; j < 4; ++j) {
    double a[4] = {x, z, vx, vz}, b[4] = {x, z, vx, vz};
    a[j] += s[j];
    b[j] -= s[j];
    const auto fa = m.evaluate(a[0], a[1], a[2], a[3]), fb = m.evaluate(b[0], b[1], b[2], b[3]);
    const double fd[2] = {(fa.Fx_N - fb.Fx_N) / (2 * s[j]), (fa.Fz_N - fb.Fz_N) / (2 * s[j])};
    for (int i = 0; i < 2; ++i) {
      const double an = j < 2 ? f0.dF_dpos[i][j] : f0.dF_dvel[i][j - 2];
      const double scale = std::abs(j < 2 ? f0.dF_dpos[1][1] : f0.dF_dvel[1][1]);  // K or C
      EXPECT_NEAR(an, fd[i], rel * scale) << where << " d F" << (i ? "z" : "x") << " / d "
                                          << names[j];
    }
  }
}

// The Jacobian of `kind` against finite differences over a half-sine bump and over a step of `step_m`, at
// the given positions on the step.
inline void expect_jacobian_on_bump_and_step(const std::string& kind, double step_m, std::initializer_list<double> xs_step) {
  const auto p = front_tyre();
  auto hs = roadvib::tyre::make_tyre(kind, p, roadvib::road::make_half_sine(0.0, 0.054, 1.7), -1.0, 3.0);
  for (double x : {0.3, 0.85, 1.37}) expect_jacobian_matches_fd(*hs, x, 0.52, 8.33, 0.2, 1e-5, kind + " half-sine");
  auto st = roadvib::tyre::make_tyre(kind, p, roadvib::road::make_step(1.0, step_m), 0.0, 2.0);
  for (double x : xs_step) expect_jacobian_matches_fd(*st, x, 0.505, 8.33, -0.1, 1e-5, kind + " step");
}

// On a flat road every tyre model is the point follower: the same forces and stiffness/damping entries at
// three positions, no horizontal force. Returns the model for further checks.
inline std::shared_ptr<const roadvib::tyre::TyreModel> expect_flat_road_equals_point_follower(const std::string& kind) {
  const auto p = front_tyre();
  auto flat = roadvib::road::make_flat();
  auto m = roadvib::tyre::make_tyre(kind, p, flat, -5, 5), point = roadvib::tyre::make_tyre("point", p, flat, -5, 5);
  for (double x : {-4.0, 0.0, 3.3}) {
    const auto a = m->evaluate(x, 0.488, 8.33, -0.2), b = point->evaluate(x, 0.488, 8.33, -0.2);
    EXPECT_NEAR(a.Fz_N, b.Fz_N, 1e-9 * b.Fz_N) << kind;
    EXPECT_NEAR(a.Fx_N, 0.0, 1e-9) << kind;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(a.dF_dpos[i][j], b.dF_dpos[i][j], 1e-6) << kind;
        EXPECT_NEAR(a.dF_dvel[i][j], b.dF_dvel[i][j], 1e-6) << kind;
      }
  }
  return m;
}

}  // namespace tyretest
