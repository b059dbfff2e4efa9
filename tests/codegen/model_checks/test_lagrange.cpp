// The generated equations of motion against Lagrange's equations, for any model: the residual r = M q'' + h
// of every coordinate (free and imposed; the generator derives it by the virtual power principle) equals
//   d/dt(dT/dqd_j) - dT/dq_j + dV/dq_j
// (Goldstein, Classical Mechanics, sec. 1.4: holonomic coordinates, possibly time-dependent constraints),
// with T and V the generated kinetic and gravity potential energies, which the generator builds along
// another path (the angular velocity from R^T dR/dt). The derivatives are taken numerically here:
// dT/dqd_j by a central difference (exact: T is quadratic in qd), dT/dq_j, dV/dq_j and the time derivative
// along the path (t + s, q + s qd + s^2/2 qdd, qd + s qdd) by five-point central differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "../test_helpers.hpp"
#include "model_under_test.hpp"
#include "registry.hpp"

namespace {

using Vec = std::vector<double>;

// Five-point central difference of f at 0 with step h (error O(h^4)).
double d5(const std::function<double(double)>& f, double h) {
  return (8.0 * (f(h) - f(-h)) - (f(2 * h) - f(-2 * h))) / (12.0 * h);
}

TEST(Lagrange, ResidualEqualsLagrangesEquations) {
  const auto& mut = roadvib::test::model_under_test();
  const auto model = roadvib::models::make_model(mut.name);
  const auto& m = *model;
  const int na = m.n_all();
  std::mt19937 rng(20240611);
  constexpr double h = 1e-3;  // s, m and rad: the states below are of order 1
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const double t = roadvib::test::uniform(rng, 1, 0.0, 1.0)[0];
    const Vec q = roadvib::test::uniform(rng, na, -0.5, 0.5), qd = roadvib::test::uniform(rng, na, -1.0, 1.0),
              qdd = roadvib::test::uniform(rng, na, -2.0, 2.0);
    Vec r(na);
    m.residual(t, q.data(), qd.data(), qdd.data(), r.data());
    EXPECT_GE(m.kinetic_energy(t, q.data(), qd.data()), 0.0);
    Vec lagrange(na), scale(na);
    for (int j = 0; j < na; ++j) {
      // p_j = dT/dqd_j at (tt, qq, vv): T is quadratic in qd, so one central difference is exact.
      auto p = [&](double tt, const Vec& qq, Vec vv) {
        vv[j] += 1.0;
        const double up = m.kinetic_energy(tt, qq.data(), vv.data());
        vv[j] -= 2.0;
        return (up - m.kinetic_energy(tt, qq.data(), vv.data())) / 2.0;
      };
      const double dp_dt = d5(
          [&](double s) {
            Vec qq(na), vv(na);
            for (int i = 0; i < na; ++i) {
              qq[i] = q[i] + s * qd[i] + 0.5 * s * s * qdd[i];
              vv[i] = qd[i] + s * qdd[i];
            }
            return p(t + s, qq, vv);
          },
          h);
      auto along_qj = [&](const std::function<double(const Vec&)>& f) {
        return d5(
            [&](double s) {
              Vec qq = q;
              qq[j] += s;
              return f(qq);
            },
            h);
      };
      const double dT_dq = along_qj([&](const Vec& qq) { return m.kinetic_energy(t, qq.data(), qd.data()); });
      const double dV_dq = along_qj([&](const Vec& qq) { return m.potential_energy(t, qq.data()); });
      lagrange[j] = dp_dt - dT_dq + dV_dq;
      scale[j] = std::max({std::abs(dp_dt), std::abs(dT_dq), std::abs(dV_dq)});
    }
    // Each row is compared at the size of its own terms, and no finer than 1e-9 of the largest row's
    // (a coordinate that moves only a light body next to the truck's body).
    const double finest = 1e-9 * *std::max_element(scale.begin(), scale.end());
    for (int j = 0; j < na; ++j) {
      EXPECT_TRUE(roadvib::test::near_rel(r[j], lagrange[j], std::max(scale[j], finest), 1e-6))
          << "coordinate " << m.coordinates()[j].name;
      worst = std::max(worst, std::abs(r[j] - lagrange[j]) / std::max({std::abs(lagrange[j]), scale[j], finest}));
    }
  }
  std::printf("%s: worst relative deviation of r from Lagrange's equations %.2e (20 random states)\n",
              mut.name.c_str(), worst);
}

}  // namespace
