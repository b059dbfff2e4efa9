// Step responses of Lamb's problem (surface point load, surface receiver): Kausel (2013) closed forms
// against the published nu = 1/4 values (Kausel 2013, fig. 2), Pekeris (1955), the Boussinesq static limits
// and an independent numerical Cagniard-de Hoop evaluation for other Poisson ratios.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/input_errors.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/reference/lamb.hpp"

namespace {

using namespace roadvib::reference;
constexpr double kPi = std::numbers::pi;

double tau_p(double nu) { return std::sqrt((1.0 - 2.0 * nu) / (2.0 - 2.0 * nu)); }
double tau_r(double nu) { return 1.0 / rayleigh_speed_ratio(nu); }

// Published values, nu = 1/4, upward load, units P/(mu r) (Kausel 2013, fig. 2).
TEST(LambStepKausel, PublishedValuesQuarter) {
  struct Row {
    double tau, uz, ur;
  };
  for (const Row& row : {Row{0.6, -0.006034, -0.019558}, Row{0.95, -0.015860, 0.009312},
                         Row{1.05, -0.104514, 0.004841}}) {
    const LambStep s = lamb_step_dimensionless(0.25, row.tau);
    EXPECT_NEAR(s.uz, row.uz, 5e-7) << "tau = " << row.tau;
    EXPECT_NEAR(s.ur, row.ur, 5e-7) << "tau = " << row.tau;
  }
  EXPECT_NEAR(lamb_step_dimensionless(0.25, 1.2).uz, 0.119366, 5e-7);
}

// Boussinesq: static surface displacement (1 - nu)/(2 pi mu r) along the load, (1 - 2 nu)/(4 pi mu r)
// radially (outward for an upward load). Vertical: exact for tau > tau_R; radial: approached like
// 1/tau^2.
TEST(LambStepKausel, StaticLimitsEveryPoisson) {
  for (double nu : {0.0, 0.1, 0.25, 1.0 / 3.0, 0.45, 0.49}) {
    EXPECT_DOUBLE_EQ(lamb_step_dimensionless(nu, tau_r(nu) + 1e-3).uz, (1.0 - nu) / (2.0 * kPi));
    EXPECT_DOUBLE_EQ(lamb_step_dimensionless(nu, 50.0).uz, (1.0 - nu) / (2.0 * kPi));
    const double static_r = (1.0 - 2.0 * nu) / (4.0 * kPi);
    const double e100 = lamb_step_dimensionless(nu, 100.0).ur - static_r;
    const double e1000 = lamb_step_dimensionless(nu, 1000.0).ur - static_r;
    EXPECT_LT(std::abs(e1000), 1e-7) << "nu = " << nu;
    EXPECT_NEAR(e100 / e1000, 100.0, 1.0) << "nu = " << nu << ": radial not converging like 1/tau^2";
  }
}

TEST(LambStepKausel, QuietBeforeP) {
  for (double nu : {0.0, 0.25, 1.0 / 3.0, 0.45}) {
    const LambStep before = lamb_step_dimensionless(nu, 0.999 * tau_p(nu));
    EXPECT_EQ(before.uz, 0.0);
    EXPECT_EQ(before.ur, 0.0);
    // Continuous at the P arrival (both start from zero).
    const LambStep after = lamb_step_dimensionless(nu, tau_p(nu) * (1.0 + 1e-9));
    EXPECT_LT(std::abs(after.uz), 1e-7);
    EXPECT_LT(std::abs(after.ur), 1e-7);
  }
}

TEST(LambStepKausel, ContinuousAtS) {
  for (double nu : {0.0, 0.25, 1.0 / 3.0, 0.45}) {
    const LambStep lo = lamb_step_dimensionless(nu, 1.0 - 1e-10);
    const LambStep hi = lamb_step_dimensionless(nu, 1.0 + 1e-10);
    EXPECT_NEAR(lo.uz, hi.uz, 1e-8) << "nu = " << nu;
    EXPECT_NEAR(lo.ur, hi.ur, 1e-8) << "nu = " << nu;
  }
}

// Pekeris (1955) for nu = 1/4, an independent closed form of the vertical component.
TEST(LambStepKausel, MatchesPekerisQuarter) {
  const double tr = tau_r(0.25);
  EXPECT_NEAR(tr, std::sqrt(3.0 + std::sqrt(3.0)) / 2.0, 1e-14);
  for (int i = 1; i < 2000; ++i) {
    const double tau = 0.5 + 2.5 * i / 2000.0;
    const double k = lamb_step_dimensionless(0.25, tau).uz;
    const double p = pekeris_uz_dimensionless(tau);
    EXPECT_NEAR(k, p, 1e-10 * std::max(1.0, std::abs(p))) << "tau = " << tau;
  }
}

// Near tau_R the vertical step response follows -f A3 / sqrt(x3 - tau^2): check the singular behaviour
// of both closed forms agrees very close to the arrival (1e-10 of tau_R away).
TEST(LambStepKausel, RayleighSingularityMatchesPekeris) {
  const double tr = tau_r(0.25);
  for (double d : {1e-4, 1e-7, 1e-10}) {
    const double tau = tr * (1.0 - d);
    EXPECT_NEAR(lamb_step_dimensionless(0.25, tau).uz / pekeris_uz_dimensionless(tau), 1.0, 1e-6);
  }
}

// Independent check for nu != 1/4 (and nu = 1/4): numerical Cagniard-de Hoop integral against the
// closed forms over the whole record, except within 0.005 of tau_R where the Cagniard integrand is
// nearly singular. Includes nu = 1/3 (cs = 150, cp = 300 m/s, the Lamb benchmark's soil: complex root pair),
// the limits nu = 0 (root x2 = a2) and nu = 0.49, and the double root at nu = 0.2630820649.
TEST(LambStepKausel, MatchesCagniardDeHoop) {
  for (double nu : {0.0, 0.25, 0.2630820649, 1.0 / 3.0, 0.45, 0.49}) {
    const double tp = tau_p(nu), tr = tau_r(nu);
    double worst_z = 0.0, worst_r = 0.0;
    for (int i = 1; i < 120; ++i) {
      const double tau = tp + (2.5 - tp) * i / 120.0;
      if (std::abs(tau - tr) < 0.005) continue;
      const LambStep k = lamb_step_dimensionless(nu, tau);
      const LambStep c = cagniard_step_dimensionless(nu, tau);
      worst_z = std::max(worst_z, std::abs(k.uz - c.uz));
      worst_r = std::max(worst_r, std::abs(k.ur - c.ur));
    }
    EXPECT_LT(worst_z, 1e-9) << "nu = " << nu;
    EXPECT_LT(worst_r, 1e-9) << "nu = " << nu;
  }
}

// The Cagniard evaluation by itself reaches the Boussinesq limits (it does not use Kausel's formulas).
TEST(LambStepCagniard, StaticLimits) {
  for (double nu : {0.0, 1.0 / 3.0, 0.45}) {
    const LambStep c = cagniard_step_dimensionless(nu, 1000.0);
    EXPECT_NEAR(c.uz, (1.0 - nu) / (2.0 * kPi), 1e-9) << "nu = " << nu;
    EXPECT_NEAR(c.ur, (1.0 - 2.0 * nu) / (4.0 * kPi), 1e-7) << "nu = " << nu;
  }
}

// Rayleigh speed: the root satisfies the unrationalised Rayleigh equation
// (2 - xi^2)^2 = 4 sqrt(1 - a2 xi^2) sqrt(1 - xi^2), xi = cR/cs; close to Viktorov's approximation
// (0.87 + 1.12 nu) / (1 + nu) (within its 0.5 % accuracy).
TEST(LambStepKausel, RayleighSpeed) {
  for (double nu : {0.0, 0.1, 0.25, 1.0 / 3.0, 0.45, 0.499}) {
    const double xi = rayleigh_speed_ratio(nu), x2 = xi * xi;
    const double a2 = (1.0 - 2.0 * nu) / (2.0 - 2.0 * nu);
    EXPECT_NEAR((2.0 - x2) * (2.0 - x2), 4.0 * std::sqrt(1.0 - a2 * x2) * std::sqrt(1.0 - x2), 1e-12);
    EXPECT_NEAR(xi, (0.87 + 1.12 * nu) / (1.0 + nu), 5e-3) << "nu = " << nu;
  }
}

TEST(LambStepResponse, DimensionalScaling) {
  const HalfSpace hs{150.0, 300.0, 1900.0};
  EXPECT_NEAR(poisson_ratio(hs), 1.0 / 3.0, 1e-15);
  const double mu = 1900.0 * 150.0 * 150.0, r = 8.0, t = 0.06;
  const LambStep d = lamb_step_response(hs, r, t);
  const LambStep n = lamb_step_dimensionless(1.0 / 3.0, t * 150.0 / r);
  EXPECT_DOUBLE_EQ(d.uz, n.uz / (mu * r));
  EXPECT_DOUBLE_EQ(d.ur, n.ur / (mu * r));
  const LambArrivals a = lamb_arrivals(hs, r);
  EXPECT_DOUBLE_EQ(a.p_s, r / 300.0);
  EXPECT_DOUBLE_EQ(a.s_s, r / 150.0);
  EXPECT_NEAR(a.rayleigh_s, r / (150.0 * rayleigh_speed_ratio(1.0 / 3.0)), 1e-15);
}

TEST(LambStepResponse, BadInputNamesItem) {
  using roadvib::test::item_of;
  EXPECT_EQ(item_of([] { poisson_ratio({150.0, 200.0, 1900.0}); }), "cp_m_s");  // nu < 0
  EXPECT_EQ(item_of([] { poisson_ratio({-1.0, 300.0, 1900.0}); }), "cs_m_s");
  EXPECT_EQ(item_of([] { poisson_ratio({150.0, 300.0, 0.0}); }), "rho_kg_m3");
  EXPECT_EQ(item_of([] { lamb_step_response({150.0, 300.0, 1900.0}, 0.0, 0.1); }), "r_m");
  EXPECT_EQ(item_of([] { lamb_step_dimensionless(0.5, 1.0); }), "poisson");
  EXPECT_EQ(item_of([] { lamb_step_dimensionless(-0.1, 1.0); }), "poisson");
}

}  // namespace
