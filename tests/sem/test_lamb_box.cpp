// Lamb's problem on the spectral-element box at full size (the benchmark case: Cs = 150 m/s, Cp = 300 m/s,
// rho = 1900 kg/m^3, Ricker f0 = 15 Hz, receivers at 8, 16 and 24 m): relative L2 error of vz and vr
// against the closed form (Kausel 2013, tests/reference, independent of the solver) below 5 % at the
// default resolution, and decreasing under refinement (observed rate printed). Then: a layered run whose
// layers all have the same properties reproduces the homogeneous run (exactly when the interfaces fall on
// element faces of the same grid; within the discretisation error when they move the grid).
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <sstream>

#include "roadvib/reference/lamb.hpp"
#include "roadvib/sem/point_load_box.hpp"

using namespace roadvib;
using namespace roadvib::sem;

namespace {

const auto soil = fem::Material::from_speeds("soil", 150, 300, 1900, 0, "soil");

PointLoadBoxCase base_case() {
  PointLoadBoxCase c;
  c.layers = {{0, soil}};
  c.receiver_distances_m = {8, 16, 24};
  c.progress = false;
  return c;
}

/// Worst relative L2 error of vz, vr over the receivers, windows P - 1.5/f0 .. Rayleigh + 1.5/f0.
double worst_error(const PointLoadBoxResult& r) {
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
    worst = std::max({worst, reference::relative_l2_error(t, r.recorder.series(k, 5), rz, a, b),
                      reference::relative_l2_error(t, r.recorder.series(k, 4), rr, a, b)});
  }
  return worst;
}

}  // namespace

TEST(SemLamb, FullSizeErrorBelowFivePercentAndConverging) {
  std::vector<double> ppw{4, 5, 6}, h, err;
  for (double p : ppw) {
    auto c = base_case();
    c.points_per_wavelength = p;
    c.extent_m = 36;  // the same box for every resolution
    std::ostringstream log;
    const auto r = run_point_load_box(c, log);
    h.push_back(r.input.size_m);
    err.push_back(worst_error(r));
    std::printf("points per wavelength %.0f (h = %.3f m, %zu elements): worst error %.2f %%\n", p, h.back(),
                r.n_elements, 100 * err.back());
  }
  for (std::size_t i = 1; i < err.size(); ++i) {
    EXPECT_LT(err[i], err[i - 1]);
    std::printf("observed rate between h = %.3f and %.3f m: %.2f\n", h[i - 1], h[i],
                std::log(err[i - 1] / err[i]) / std::log(h[i - 1] / h[i]));
  }
  EXPECT_LT(err.back(), 0.05);  // the default resolution (6 points per wavelength)
}

TEST(SemLamb, LayeredWithEqualLayersReproducesHomogeneous) {
  auto c = base_case();
  c.receiver_distances_m = {4, 8};
  c.size_m = 2.0;
  c.extent_m = 14;
  c.absorbing_layer_m = 0;  // dashpots only: the same grid whatever the layers (the layer grades the partition)
  c.duration_s = 0.25;
  c.dt_s = 3e-4;  // one step for all three runs, so that the histories compare sample by sample
  std::ostringstream log;
  const auto hom = run_point_load_box(c, log);
  // Interfaces at 4 m and 10 m depth: on the 2 m grid lines, so the grid is the same.
  auto same = c;
  same.layers = {{4, soil}, {6, soil}, {0, soil}};
  const auto lay = run_point_load_box(same, log);
  ASSERT_EQ(lay.n_elements, hom.n_elements);
  double peak = 0, diff = 0;
  for (std::size_t r = 0; r < 2; ++r)
    for (int k = 0; k < 9; ++k)
      for (std::size_t i = 0; i < hom.recorder.t_s().size(); ++i) {
        peak = std::max(peak, std::abs(hom.recorder.series(r, k)[i]));
        diff = std::max(diff, std::abs(hom.recorder.series(r, k)[i] - lay.recorder.series(r, k)[i]));
      }
  EXPECT_LE(diff, 1e-12 * peak);
  // Interfaces at 3.1 m and 7.3 m: the grid gets extra element faces there; the vertical velocity then
  // agrees within the discretisation error (a few % of the peak at this resolution).
  auto moved = c;
  moved.layers = {{3.1, soil}, {4.2, soil}, {0, soil}};
  const auto mov = run_point_load_box(moved, log);
  EXPECT_GT(mov.n_elements, hom.n_elements);
  double pz = 0, dz = 0;
  for (std::size_t i = 0; i < hom.recorder.t_s().size(); ++i) {
    pz = std::max(pz, std::abs(hom.recorder.series(1, 5)[i]));
    dz = std::max(dz, std::abs(hom.recorder.series(1, 5)[i] - mov.recorder.series(1, 5)[i]));
  }
  std::printf("moved interfaces: max |dvz| at 8 m = %.3g of the peak\n", dz / pz);
  EXPECT_LT(dz / pz, 0.03);
}
