// Shared helpers of the tyre tests: reference truck tyre data and a finite-difference Jacobian check.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

}  // namespace tyretest
