// Lamb's problem, scaled down for CI: the response depends only on distance over
// wavelength, so a higher Ricker frequency on a small hemisphere (R = 10 m, tet10) stands for the
// full-size case (Cs = 150 m/s, f0 = 15 Hz, 8-24 m, run by `lamb` and the benchmark). The surface vertical
// and radial velocities at the receivers are compared with the closed form (Kausel 2013, convolved with
// the Ricker source; tests/reference, independent of the FEM) over the window from the P arrival to the
// Rayleigh arrival, each widened by 1.5 / f0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "roadvib/hemisphere/point_load.hpp"
#include "roadvib/reference/lamb.hpp"

using namespace roadvib;
using namespace roadvib::hemisphere;

namespace {

struct Errors {
  double vz, vr;
};

Errors lamb_errors(const PointLoadResult& res, std::size_t r, double d) {
  const auto& c = res.input;
  const auto& m = c.layers[0].material;
  const reference::HalfSpace hs{m.cs_m_s(), m.cp_m_s(), m.rho_kg_m3};
  const double cr = hs.cs_m_s * reference::rayleigh_speed_ratio(reference::poisson_ratio(hs));
  const auto& t = res.recorder.t_s();
  const auto ref = reference::lamb_ricker_velocity(hs, d, c.f0_hz, c.t0_s, c.force_N, t);
  std::vector<double> rz, rr;
  for (const auto& v : ref) rz.push_back(v[0]), rr.push_back(v[1]);
  const double a = std::max(0.0, c.t0_s + d / hs.cp_m_s - 1.5 / c.f0_hz), b = c.t0_s + d / cr + 1.5 / c.f0_hz;
  // Receivers lie along +y: the radial component is v_y (series 4), the vertical v_z (series 5).
  return {reference::relative_l2_error(t, res.recorder.series(r, 5), rz, a, b),
          reference::relative_l2_error(t, res.recorder.series(r, 4), rr, a, b)};
}

}  // namespace

// Scaled case: Cs = 150 m/s, Cp = 300 m/s (nu = 1/3), f0 = 30 Hz (lambda_S = 5 m at f0), receivers at
// 3 and 6 m (0.6 and 1.2 lambda_S), R = 10 m, tet10 of 1 m (5 elements, 10 nodes per lambda_S at f0,
// 4 at f_max = 2.5 f0). About 140 k unknowns.
//
// The 5 % of the full-size case (test_lamb_box) is NOT reached at this size. Measured (lamb
// --ricker-f0-hz 30 --radius-m 10 --size-m X --receivers-m 3,6): size 1.5 m: vz 69 % / 70 %, vr 24 % / 59 %
// (3 m / 6 m); size 1.0 m: vz 27.6 % / 38.4 %, vr 13.1 % / 20.5 %. The bounds below are those measured
// values plus a margin of about 20 % of them, so the test guards against regressions (and checks that the
// error is far below the 1.5 m level), not the 5 % criterion.
TEST(GroundLamb, ScaledHomogeneousHalfSpaceAgainstTheClosedForm) {
  PointLoadCase c;
  c.layers = {{0, fem::Material::from_speeds("halfspace", 150, 300, 1900, 0, "halfspace")}};
  c.f0_hz = 30;
  c.receiver_distances_m = {3, 6};
  c.radius_m = 10;
  c.size_m = 1.0;
  c.order = 2;
  c.duration_s = 0.143;  // the end of the 6 m window, t0 + 6 / c_R + 1.5 / f0
  c.progress = false;
  std::ostringstream log;
  const PointLoadResult res = run_point_load(c, log);
  std::printf("%s", log.str().c_str());
  const double bound_vz[2] = {0.33, 0.46}, bound_vr[2] = {0.16, 0.25};
  for (std::size_t r = 0; r < 2; ++r) {
    const Errors e = lamb_errors(res, r, c.receiver_distances_m[r]);
    std::printf("receiver %s: relative L2 error vz %.2f %%, vr %.2f %%\n", res.recorder.receivers()[r].name.c_str(),
                100 * e.vz, 100 * e.vr);
    EXPECT_LT(e.vz, bound_vz[r]);
    EXPECT_LT(e.vr, bound_vr[r]);
  }
}
