// Lamb's problem on the hexahedral hemisphere at full size (Cs = 150 m/s, Cp = 300 m/s, rho = 1900 kg/m^3,
// Ricker f0 = 15 Hz, receivers 4-24 m, lamb's defaults: order 4, 6 GLL intervals per shear wavelength, R = 48 m)
// against the closed form (Kausel 2013, tests/reference): relative L2 of vz and vr in the arrivals' windows
// below 5 % (the route's requirement) and falling under refinement; then the validation case's layered soil
// against the layered reference (wavenumber integration, tests/reference/layered.hpp) on R = 48 m.
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <sstream>

#include "roadvib/curved_sem/point_load.hpp"
#include "roadvib/reference/lamb.hpp"
#include "roadvib/reference/layered.hpp"

using namespace roadvib;
using namespace roadvib::curved_sem;

namespace {

/// Worst relative L2 error of vz, vr over the receivers in [P arrival - 1.5 / f0, Rayleigh arrival + 1.5 / f0]
/// against the closed form of the homogeneous half-space.
double worst_lamb_error(const HexPointLoadResult& r) {
  const reference::HalfSpace hs{150, 300, 1900};
  const double cr = 150 * reference::rayleigh_speed_ratio(reference::poisson_ratio(hs));
  double worst = 0;
  const auto& t = r.recorder.t_s();
  for (std::size_t k = 0; k < r.input.receiver_distances_m.size(); ++k) {
    const double d = r.input.receiver_distances_m[k];
    const auto ref = reference::lamb_ricker_velocity(hs, d, r.input.f0_hz, r.input.t0_s, r.input.force_N, t);
    std::vector<double> rz, rr;
    for (const auto& v : ref) rz.push_back(v[0]), rr.push_back(v[1]);
    const double a = std::max(0.0, r.input.t0_s + d / 300 - 1.5 / r.input.f0_hz);
    const double b = std::min(t.back(), r.input.t0_s + d / cr + 1.5 / r.input.f0_hz);
    const double ez = reference::relative_l2_error(t, r.recorder.series(k, 5), rz, a, b);
    const double er = reference::relative_l2_error(t, r.recorder.series(k, 4), rr, a, b);
    std::printf("  r%gm: vz %.2f %%, vr %.2f %%\n", d, 100 * ez, 100 * er);
    worst = std::max({worst, ez, er});
  }
  return worst;
}

}  // namespace

TEST(CurvedSemLamb, HomogeneousWithinFivePercentAndConverging) {
  std::vector<double> err, h;
  for (double ppw : {4.5, 6.0}) {  // measured: 3.0 % and 1.3 %
    HexPointLoadCase c;
    c.layers = {{0, fem::Material::from_speeds("soil", 150, 300, 1900, 0, "soil")}};
    c.points_per_wavelength = ppw;
    c.progress = false;
    std::ostringstream log;
    const auto r = run_hex_point_load(c, log);
    std::printf("%s", log.str().c_str());
    h.push_back(r.input.size_m);
    err.push_back(worst_lamb_error(r));
    std::printf("h %.3f m: worst %.2f %%\n", h.back(), 100 * err.back());
  }
  EXPECT_LT(err.back(), 0.02);  // the route's goal (5 % is its requirement)
  // h^p with p >= 2 at least between the two sizes (measured about 3).
  EXPECT_LT(err.back(), err.front() * std::pow(h.back() / h.front(), 2)) << "no convergence under refinement";
}

TEST(CurvedSemLamb, LayeredSoilAgainstTheLayeredReference) {
  // The validation case's layers (elastic), Ricker 15 Hz at t0 = 0.08 s, 0.4 s, receivers 4-24 m.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<reference::SoilLayer> stack{{1.5, 130, 260, 1800, 0}, {2.5, 180, 360, 1850, 0}, {inf, 250, 500, 1900, 0}};
  HexPointLoadCase c;
  reference::LayeredHalfSpace soil;
  for (const auto& l : stack) {
    c.layers.push_back({l.thickness_m, fem::Material::from_speeds("layer", l.cs_m_s, l.cp_m_s, l.rho_kg_m3, 0, "layer")});
    soil.layers.push_back({std::isfinite(l.thickness_m) ? l.thickness_m : 0.0, l.cs_m_s, l.cp_m_s, l.rho_kg_m3, 0});
  }
  c.receiver_distances_m = {4, 12, 24};
  c.t0_s = 0.08, c.duration_s = 0.4, c.progress = false;  // R = 2 r_max = 48 m
  std::ostringstream log;
  const auto r = run_hex_point_load(c, log);
  std::printf("%s", log.str().c_str());
  const auto& t = r.recorder.t_s();
  double worst = 0;
  // The window of lamb's layered figures: the fastest P arrival to the slowest layer's Rayleigh arrival.
  const double cp_max = 500, cr_min = 130 * reference::rayleigh_speed_ratio(reference::poisson_ratio({130, 260, 1800}));
  const auto ref = reference::layered_ricker_velocity(soil, c.receiver_distances_m, c.f0_hz, c.t0_s, c.force_N, t);
  for (std::size_t k = 0; k < c.receiver_distances_m.size(); ++k) {
    const double d = c.receiver_distances_m[k];
    std::vector<double> rz, rr;
    for (const auto& v : ref[k]) rz.push_back(v[0]), rr.push_back(v[1]);
    const double a = std::max(0.0, c.t0_s + d / cp_max - 1.5 / c.f0_hz), b = std::min(t.back(), c.t0_s + d / cr_min + 1.5 / c.f0_hz);
    const double ez = reference::relative_l2_error(t, r.recorder.series(k, 5), rz, a, b);
    const double er = reference::relative_l2_error(t, r.recorder.series(k, 4), rr, a, b);
    std::printf("  r%gm: vz %.2f %%, vr %.2f %%\n", d, 100 * ez, 100 * er);
    worst = std::max({worst, ez, er});
  }
  EXPECT_LT(worst, 0.05);
}
