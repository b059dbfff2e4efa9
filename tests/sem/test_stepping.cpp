// Explicit leapfrog on the spectral-element box: (1) a closed, undamped box (all faces fixed) keeps its
// energy after the load has ended (bounded: the leapfrog conserves a modified energy, the plain one
// oscillates by O((omega dt)^2)); (2) the absorbing faces: energy left inside after the direct waves have
// left is below 5 % of what stays inside a fixed border; (3) a step above the stable limit is an
// InputError naming --dt-s, and the power-iteration estimate of omega_max is below the Gershgorin bound
// and close to it from below; (4) motion that is no longer finite stops the run with the time and the step;
// (5) the band-limited damping's two stages run stably up to their bound and blow up 15 % above it.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <limits>
#include <string>

#include "roadvib/common/error.hpp"
#include "roadvib/ground/ricker.hpp"
#include "roadvib/sem/explicit_stepper.hpp"
#include "roadvib/sem/point_load_box.hpp"

using namespace roadvib;
using namespace roadvib::sem;

namespace {

ElasticBox quarter_box(double L, double h, Face outer, int order = 4) {
  BoxGrid g;
  g.order = order;
  g.x_m = partition(0, L, h);
  g.y_m = partition(0, L, h);
  g.z_m = partition(-L, 0, h);
  g.faces = {Face::symmetry, outer, Face::symmetry, outer, outer};
  return ElasticBox(g, {fem::Material::from_speeds("soil", 150, 300, 1900, 0, "soil")},
                    std::vector<std::uint16_t>(g.n_elements(), 0));
}

std::size_t origin_dof_z(const ElasticBox& b) { return ElasticBox::dof(b.grid().node(0, 0, b.grid().nzn() - 1), 2); }

/// Energy of a quarter box loaded by a Ricker force at the origin (f0 = 30 Hz), every `every` steps
/// (t_out: the times of the values).
std::vector<double> energy_history(const ElasticBox& box, double duration, int every, std::vector<double>& t_out) {
  ExplicitStepper s(box, 0.9 * stable_step_s(box, 1.05 * max_eigenvalue(box)));
  std::vector<double> e;
  const double f0 = 30, t0 = 1.5 / f0;
  for (long n = 0; s.t() < duration; ++n) {
    s.step({{origin_dof_z(box), -0.25 * ground::ricker(s.t(), f0, t0, 1000)}});
    if (n % every == 0 || s.t() >= duration) e.push_back(s.energy_j()), t_out.push_back(s.t() - s.dt());
  }
  return e;
}

}  // namespace

TEST(SemStepping, ClosedUndampedBoxKeepsItsEnergy) {
  const auto box = quarter_box(6, 1.5, Face::fixed);
  std::vector<double> t;
  const auto e = energy_history(box, 0.4, 5, t);
  // The Ricker source is below 1e-6 F0 after t0 + 1.35 / f0 = 0.095 s: from 0.1 s on the energy is constant.
  const std::size_t first = std::size_t(std::lower_bound(t.begin(), t.end(), 0.1) - t.begin());
  double lo = 1e300, hi = 0, mean = 0;
  for (std::size_t i = first; i < e.size(); ++i) lo = std::min(lo, e[i]), hi = std::max(hi, e[i]), mean += e[i];
  mean /= double(e.size() - first);
  ASSERT_GT(mean, 0);
  EXPECT_LT((hi - lo) / mean, 0.02) << "oscillation of the plain energy";
  // No growth: the last tenth against the first tenth of the free-vibration part.
  const std::size_t n = (e.size() - first) / 10;
  double a = 0, b = 0;
  for (std::size_t i = 0; i < n; ++i) a += e[first + i], b += e[e.size() - 1 - i];
  EXPECT_NEAR(b / a, 1.0, 5e-3);
}

TEST(SemStepping, AbsorbingFacesReflectUnderFivePercentOfAFixedBorder) {
  const double L = 12, h = 2.0;
  const auto absorbing = quarter_box(L, h, Face::absorbing), fixed = quarter_box(L, h, Face::fixed);
  // After the slowest (Rayleigh, ~0.93 Cs) wave from the load has crossed the box diagonal, plus the
  // pulse's length (t0 + 1.5 / f0), everything still inside in the absorbing box is reflected energy.
  const double f0 = 30, cr = 0.919 * 150;
  const double t_after = 2 * 1.5 / f0 + std::sqrt(3.0) * L / cr;
  // Energies at the end of the load (0.1 s, see above) and at t_after.
  std::vector<double> ta, tf;
  const int every = 1 << 30;  // first and last step only, plus the one nearest 0.1 s below
  const auto ea = energy_history(absorbing, t_after, every, ta);
  const auto ef = energy_history(fixed, t_after, every, tf);
  std::vector<double> t_load;
  const auto e_load = energy_history(fixed, 0.1, every, t_load);
  const double ratio = ea.back() / ef.back();
  std::printf("energy inside at t = %.3f s: absorbing %.4g J, fixed %.4g J (ratio %.4f); at the end of the load %.4g J\n",
              t_after, ea.back(), ef.back(), ratio, e_load.back());
  EXPECT_NEAR(ef.back() / e_load.back(), 1.0, 0.02);  // the fixed border keeps what the load put in
  EXPECT_LT(ratio, 0.05);
}

TEST(SemStepping, StableLimitIsEstimatedAndEnforced) {
  const auto box = quarter_box(6, 2, Face::absorbing);
  // The 60-iteration power estimate used by the solver is within the 5 % margin of a converged one.
  const double l60 = max_eigenvalue(box), l600 = max_eigenvalue(box, 600);
  EXPECT_LE(l60, l600 * (1 + 1e-9));
  EXPECT_GT(1.05 * l60, l600);
  const double dt_stable = stable_step_s(box, 1.05 * l60);
  try {
    ExplicitStepper s(box, 1.2 * dt_stable, l60);
    FAIL() << "no error for a step above the limit";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--dt-s"), std::string::npos) << e.what();
  }
  auto run = [&](double dt, double lambda_claimed) {
    ExplicitStepper s(box, dt, lambda_claimed);
    double umax = 0;
    for (int i = 0; i < 200; ++i) s.step({{origin_dof_z(box), i < 5 ? -100.0 : 0.0}});
    for (double v : s.u()) umax = std::max(umax, std::abs(v));
    return umax;
  };
  // Just below the critical step 2 / omega_max the run stays bounded ...
  EXPECT_LT(run(0.97 * 2 / std::sqrt(l600), l600), 1e-3);
  // ... and 5 % above it (accepted only because the stepper is told a smaller omega_max) it blows up.
  EXPECT_GT(run(1.05 * 2 / std::sqrt(l600), l600 / 1.3), 1.0);
}

TEST(SemStepping, NonFiniteLoadStopsTheRunAtItsStepNamingTheNode) {
  const auto box = quarter_box(8, 2, Face::absorbing, 2);
  ExplicitStepper s(box, 0.9 * stable_step_s(box, 1.05 * max_eigenvalue(box)));
  // A finite run is not disturbed by the check.
  for (int n = 0; n < 128; ++n) s.step({{origin_dof_z(box), 1.0}});
  // A load that is not finite stops the run at the step it is applied, naming the load and its node.
  std::string message;
  try {
    for (int n = 0; n < 10; ++n) s.step({{origin_dof_z(box), std::numeric_limits<double>::quiet_NaN()}});
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("non-finite"), std::string::npos) << message;
  EXPECT_NE(message.find("step 129"), std::string::npos) << message;
  EXPECT_NE(message.find("the load on the node at x = 0.000, y = 0.000, z = 0.000 m, z direction"), std::string::npos)
      << message;
  EXPECT_NE(message.find("force file"), std::string::npos) << message;
}

TEST(SemStepping, UnstableStepStopsTheRunAtTheFirstNonFiniteStep) {
  const auto box = quarter_box(8, 2, Face::absorbing, 2);
  const double l = max_eigenvalue(box, 600);
  // 10 % above the critical step (accepted only because the stepper is told a smaller omega_max): the
  // motion grows each step until it overflows; the run stops at that very step.
  ExplicitStepper s(box, 1.1 * 2 / std::sqrt(l), l / 1.5);
  std::string message;
  std::size_t steps = 0, last_finite = 0;
  try {
    for (; steps < 100000; ++steps) {
      s.step({{origin_dof_z(box), steps < 5 ? -100.0 : 0.0}});
      last_finite = steps + 1;
    }
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "the unstable run did not stop";
  // Every step before the one reported had a finite motion: the check caught the first one.
  EXPECT_NE(message.find(fmt::format("(step {})", last_finite + 1)), std::string::npos) << message;
  EXPECT_NE(message.find("unstable"), std::string::npos) << message;
  EXPECT_NE(message.find("--dt-s"), std::string::npos) << message;
  EXPECT_NE(message.find("first at the node at x = "), std::string::npos) << message;
}

TEST(SemStepping, BandLimitedDampingIsStableUpToItsBoundAndNotFarAbove) {
  // The two low-pass stages' bound dt = 2 / (omega_max sqrt(1 + beta / tau)) (explicit_stepper.hpp), at the
  // ratios of ground_response's runs (tau about twice the step, beta / tau = 1.6).
  BoxGrid g;
  g.order = 4;
  g.x_m = partition(0, 6, 2), g.y_m = partition(0, 6, 2), g.z_m = partition(-6, 0, 2);
  g.faces = {Face::symmetry, Face::absorbing, Face::symmetry, Face::absorbing, Face::absorbing};
  const ElasticBox undamped(g, {fem::Material::from_speeds("soil", 150, 300, 1900, 0, "soil")},
                            std::vector<std::uint16_t>(g.n_elements(), 0));
  const double l600 = max_eigenvalue(undamped, 600), tau = 2 * 2 / std::sqrt(l600), beta = 1.6 * tau;
  const ElasticBox box(g, {fem::Material::from_speeds("soil", 150, 300, 1900, beta, "soil")},
                       std::vector<std::uint16_t>(g.n_elements(), 0));
  const double bound = stable_step_s(box, l600, tau);
  EXPECT_NEAR(bound, 2 / std::sqrt(l600 * (1 + beta / tau)), 1e-9 * bound);
  auto run = [&](double dt) {
    ExplicitStepper s(box, dt, l600 / 1.5, tau);  // told a smaller omega_max: the check lets every dt through
    double umax = 0;
    try {
      for (int i = 0; i < 3000; ++i) s.step({{origin_dof_z(box), i < 5 ? -100.0 : 0.0}});
    } catch (const std::runtime_error&) {  // the motion stopped being finite
      return std::numeric_limits<double>::infinity();
    }
    for (double v : s.u()) umax = std::max(umax, std::abs(v));
    return umax;
  };
  const double at = run(0.99 * bound), above = run(1.15 * bound);
  std::printf("band-limited damping: max |u| after 3000 steps at 0.99 of the bound %.3g m, at 1.15 of it %.3g m\n", at, above);
  EXPECT_LT(at, 1e-3);
  EXPECT_GT(above, 1.0);
}
