// Local time stepping (ExplicitStepper with LocalTimeStepping; Diaz and Grote, SIAM J. Sci. Comput. 31 (2009)
// 1985) on a quarter box whose top element layer is a stiff "road" over soft damped soil:
// (1) with one substep it is the plain leapfrog (to rounding);
// (2) at the coarse step with the planned substeps it reproduces the plain scheme run at the fine step
//     everywhere (the reference that the Lamb tests verify), to well under 1 % of the peak velocity;
// (3) undamped and closed, its energy stays bounded over many steps (no slow instability);
// (4) too few substeps for the stiff layer is an InputError naming --dt-s (found by the LTS operator's
//     power iteration), as is a damped fine element;
// (5) with a perfectly matched layer through which the stiff layer runs, it stays stable and absorbs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

#include "roadvib/common/error.hpp"
#include "roadvib/ground/ricker.hpp"
#include "roadvib/sem/elastic_box.hpp"
#include "roadvib/sem/explicit_stepper.hpp"
#include "roadvib/sem/point_load_box.hpp"

using namespace roadvib;
using namespace roadvib::sem;

namespace {

struct StiffTopBox {
  ElasticBox box;
  std::vector<std::uint8_t> fine;
};

/// Quarter box W x W x 6 m of 2 m soil elements (Cs 150, Cp 300 m/s, beta as given) under a 0.4 m layer of
/// Cp 1500 m/s (undamped) on y < strip_m, faces as given.
StiffTopBox stiff_top_box(Face outer, double beta_soil, double W = 8, double strip_m = 1e9) {
  BoxGrid g;
  g.order = 4;
  g.x_m = partition(0, W, 2);
  g.y_m = partition(0, W, 2);
  g.z_m = partition(-6, 0, 2, {-0.4});
  g.faces = {Face::symmetry, outer, Face::symmetry, outer, outer};
  std::vector<std::uint16_t> region(g.n_elements(), 0);
  std::vector<std::uint8_t> fine(g.n_elements(), 0);
  for (std::size_t ez = 0; ez < g.nez(); ++ez)
    for (std::size_t ey = 0; ey < g.ney(); ++ey)
      for (std::size_t ex = 0; ex < g.nex(); ++ex)
        if (g.z_m[ez] >= -0.4 - 1e-9 && g.y_m[ey] < strip_m - 1e-9)
          region[g.element(ex, ey, ez)] = 1, fine[g.element(ex, ey, ez)] = 1;
  ElasticBox box(g,
                 {fem::Material::from_speeds("soil", 150, 300, 1900, beta_soil, "soil"),
                  fem::Material::from_speeds("road", 750, 1500, 2300, 0, "road")},
                 region);
  return {std::move(box), std::move(fine)};
}

std::size_t origin_dof_z(const ElasticBox& b) { return ElasticBox::dof(b.grid().node(0, 0, b.grid().nzn() - 1), 2); }

struct Trace {
  std::vector<double> t, v;
};

/// The vertical displacement at (0, 6 m, 0) every `every` steps under a Ricker force (20 Hz) at the origin.
Trace trace(ExplicitStepper& s, const ElasticBox& box, long n_steps, int every) {
  const auto& g = box.grid();
  const std::size_t rec = ElasticBox::dof(g.node(0, 3 * std::size_t(g.order), g.nzn() - 1), 2);
  const double f0 = 20, t0 = 1.5 / f0;
  Trace tr;
  for (long n = 0; n < n_steps; ++n) {
    s.step({{origin_dof_z(box), -0.25 * ground::ricker(s.t(), f0, t0, 1000)}});
    if ((n + 1) % every == 0) tr.t.push_back(s.t()), tr.v.push_back(s.u()[rec]);
  }
  return tr;
}

}  // namespace

TEST(SemLocalTimeStepping, OneSubstepIsThePlainLeapfrog) {
  const auto m = stiff_top_box(Face::absorbing, 2e-4);
  const double lmax = max_eigenvalue(m.box);
  const double dt = 0.9 * stable_step_s(m.box, 1.05 * lmax);
  ExplicitStepper plain(m.box, dt, lmax), lts(m.box, dt, LocalTimeStepping{m.fine, 1});
  const long n = long(0.1 / dt);
  const auto a = trace(plain, m.box, n, 1), b = trace(lts, m.box, n, 1);
  ASSERT_EQ(a.v.size(), b.v.size());
  double peak = 0, diff = 0;
  for (std::size_t i = 0; i < a.v.size(); ++i) peak = std::max(peak, std::abs(a.v[i])), diff = std::max(diff, std::abs(a.v[i] - b.v[i]));
  ASSERT_GT(peak, 0);
  EXPECT_LT(diff / peak, 1e-10);
}

TEST(SemLocalTimeStepping, CoarseStepWithSubstepsMatchesTheFineGlobalStep) {
  const auto m = stiff_top_box(Face::absorbing, 2e-4);
  const auto plan = plan_local_time_stepping(m.box, m.fine);
  ASSERT_GE(plan.substeps, 3) << "the stiff layer must need substeps for this test to mean anything";
  EXPECT_GT(plan.coarse_stable_dt_s, 3 * plan.fine_stable_dt_s);
  ExplicitStepper lts(m.box, plan.dt_s, LocalTimeStepping{m.fine, plan.substeps});
  ExplicitStepper plain(m.box, plan.dt_s / plan.substeps);
  const double T = 0.12;  // the Rayleigh wave (~140 m/s) has passed 6 m, the box's border not yet reflected back
  const long n = long(T / plan.dt_s);
  const auto a = trace(plain, m.box, n * plan.substeps, plan.substeps), b = trace(lts, m.box, n, 1);
  ASSERT_EQ(a.v.size(), b.v.size());
  double peak = 0, e2 = 0, r2 = 0;
  for (std::size_t i = 0; i < a.v.size(); ++i) {
    peak = std::max(peak, std::abs(a.v[i]));
    e2 += (a.v[i] - b.v[i]) * (a.v[i] - b.v[i]), r2 += a.v[i] * a.v[i];
  }
  ASSERT_GT(peak, 1e-9);
  EXPECT_LT(std::sqrt(e2 / r2), 5e-3) << "relative L2 difference, " << plan.substeps << " substeps";
}

TEST(SemLocalTimeStepping, ClosedUndampedBoxEnergyStaysBounded) {
  const auto m = stiff_top_box(Face::fixed, 0);
  const auto plan = plan_local_time_stepping(m.box, m.fine);
  ExplicitStepper s(m.box, plan.dt_s, LocalTimeStepping{m.fine, plan.substeps});
  EXPECT_LT(s.lts_stability_ratio(), 1);
  std::vector<double> e;
  const double f0 = 20, t0 = 1.5 / f0;
  for (int n = 0; n < 2000; ++n) {
    s.step({{origin_dof_z(m.box), -0.25 * ground::ricker(s.t(), f0, t0, 1000)}});
    if (s.t() > 0.15 && n % 20 == 0) e.push_back(s.energy_j());
  }
  ASSERT_GT(e.size(), 50u);
  const double lo = *std::min_element(e.begin(), e.end()), hi = *std::max_element(e.begin(), e.end());
  ASSERT_GT(lo, 0);
  EXPECT_LT((hi - lo) / lo, 0.05) << "energy range after the load, " << plan.substeps << " substeps";
}

TEST(SemLocalTimeStepping, TooFewSubstepsOrADampedFineElementIsAnInputError) {
  auto m = stiff_top_box(Face::absorbing, 2e-4);
  const auto plan = plan_local_time_stepping(m.box, m.fine);
  ASSERT_GE(plan.substeps, 3);
  try {
    ExplicitStepper s(m.box, plan.dt_s, LocalTimeStepping{m.fine, plan.substeps / 3});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "--dt-s");
  }
  // The soil below is damped: marking it fine is refused.
  std::vector<std::uint8_t> all(m.fine.size(), 1);
  EXPECT_THROW(ExplicitStepper(m.box, plan.dt_s, LocalTimeStepping{all, plan.substeps}), InputError);
}

TEST(SemLocalTimeStepping, WithAPerfectlyMatchedLayerTheRoadStaysStableAndAbsorbs) {
  // A 2 m wide stiff strip runs along x through a 4 m perfectly matched layer on the outer faces of a 12 m
  // quarter box (d0 from the soil's P wave). The layer reads the displacement with the substepped DOFs
  // zeroed (ExplicitStepper::step): its coarse-step correction on their motion grows without bound. Against
  // the plain leapfrog at the fine step with the whole layer stretched, strip included, the response at 6 m
  // agrees while the waves cross the layer and return, and the energy left in the box decays.
  auto m = stiff_top_box(Face::absorbing, 0, 12, 2);
  m.box.add_absorbing_layer({4, 1e-3, 2, AbsorbingLayer::Kind::pml, 40, kPmlKappaMax, 300});
  const auto plan = plan_local_time_stepping(m.box, m.fine);
  ASSERT_GE(plan.substeps, 3);
  ExplicitStepper lts(m.box, plan.dt_s, LocalTimeStepping{m.fine, plan.substeps});
  ExplicitStepper plain(m.box, plan.dt_s / plan.substeps);
  const double T = 0.15;  // the Rayleigh wave (~140 m/s) reaches the layer at 8 m and returns past 6 m
  const long n = long(T / plan.dt_s);
  const auto a = trace(plain, m.box, n * plan.substeps, plan.substeps), b = trace(lts, m.box, n, 1);
  ASSERT_EQ(a.v.size(), b.v.size());
  double e2 = 0, r2 = 0;
  for (std::size_t i = 0; i < a.v.size(); ++i) e2 += (a.v[i] - b.v[i]) * (a.v[i] - b.v[i]), r2 += a.v[i] * a.v[i];
  ASSERT_GT(r2, 0);
  const double e_after_load = lts.energy_j();
  while (lts.t() < 2.0) lts.step({});
  const double e_end = lts.energy_j();
  std::printf("strip through the layer, %d substeps: relative L2 against the fine global step %.3g; energy %.3g J at "
              "%.2f s, %.3g J at %.2f s\n",
              plan.substeps, std::sqrt(e2 / r2), e_after_load, T, e_end, lts.t());
  EXPECT_LT(std::sqrt(e2 / r2), 3e-3);  // measured 1.4e-3
  ASSERT_GT(e_after_load, 0);
  EXPECT_LT(e_end, 1e-7 * e_after_load);  // measured 3.1e-9
}
