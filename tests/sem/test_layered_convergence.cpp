// Convergence of the spectral-element box on layered soil against the layered reference (exact layer stiffness
// matrices, wavenumber integration; tests/reference, independent of the solver): the validation case's three
// layers, a Ricker force of 15 Hz (f_max 37.5 Hz), receivers at 4 and 8 m, order 4, the element size halved
// from 3 to 6 GLL points per shear wavelength. The border is an absorbing layer of 50 m whose reflection lies
// below the fine grid's error (with the default layer the border's return, about 0.4 %, is the floor and hides
// the rate); the step is the same for both grids, small enough that its error does not show either.
// Checks, for the point force and for the same force spread as a Gaussian pressure (the reference takes the
// same load): the worst of vz and vr falls at least 8-fold at each receiver, and the fine grid's error stays
// at its measured level.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <sstream>

#include "roadvib/reference/lamb.hpp"
#include "roadvib/reference/layered.hpp"
#include "roadvib/sem/point_load_box.hpp"

using namespace roadvib;
using namespace roadvib::sem;

namespace {

struct Soil {
  double h, cs, cp, rho;
};
const Soil kSoil[] = {{1.5, 130, 260, 1800}, {2.5, 180, 360, 1850}, {0, 250, 500, 1900}};

PointLoadBoxCase layered_case(double ppw, double source_radius_m) {
  PointLoadBoxCase c;
  for (const auto& s : kSoil)
    c.layers.push_back({s.h, fem::Material::from_speeds("soil", s.cs, s.cp, s.rho, 0, "soil")});
  c.receiver_distances_m = {4, 8};
  c.points_per_wavelength = ppw;
  c.dt_s = 1e-4;
  c.absorbing_layer_m = 50, c.absorbing_amplitude = 0.01;
  c.source_radius_m = source_radius_m;
  c.progress = false;
  return c;
}

/// Worst relative L2 error of vz and vr per receiver, over P arrival (fastest Cp) - 1.5/f0 .. Rayleigh arrival
/// (slowest layer) + 1.5/f0, as `lamb` prints it.
std::vector<double> errors(const PointLoadBoxResult& r) {
  reference::LayeredHalfSpace model;
  for (const auto& s : kSoil) model.layers.push_back({s.h, s.cs, s.cp, s.rho, 0.0});
  reference::LayeredSettings settings;
  settings.load_radius_m = r.input.source_radius_m;
  const auto& t = r.recorder.t_s();
  const auto& d = r.input.receiver_distances_m;
  const auto ref = reference::layered_ricker_velocity(model, d, r.input.f0_hz, r.input.t0_s, r.input.force_N, t, settings);
  const double cr = 130 * reference::rayleigh_speed_ratio(reference::poisson_ratio({130, 260, 1800}));
  std::vector<double> out;
  for (std::size_t k = 0; k < d.size(); ++k) {
    std::vector<double> rz, rr;
    for (const auto& v : ref[k]) rz.push_back(v[0]), rr.push_back(v[1]);
    const double a = std::max(0.0, r.input.t0_s + d[k] / 500 - 1.5 / r.input.f0_hz);
    const double b = std::min(t.back(), r.input.t0_s + d[k] / cr + 1.5 / r.input.f0_hz);
    out.push_back(std::max(reference::relative_l2_error(t, r.recorder.series(k, 5), rz, a, b),
                           reference::relative_l2_error(t, r.recorder.series(k, 4), rr, a, b)));
  }
  return out;
}

/// Coarse and fine errors per receiver; asserts the 8-fold fall and the fine level (fractions).
void check_convergence(double source_radius_m, const std::vector<double>& fine_level) {
  std::ostringstream log;
  const auto coarse = run_point_load_box(layered_case(3, source_radius_m), log);
  const auto fine = run_point_load_box(layered_case(6, source_radius_m), log);
  ASSERT_NEAR(fine.input.size_m, 0.5 * coarse.input.size_m, 1e-12);
  const auto ec = errors(coarse), ef = errors(fine);
  for (std::size_t k = 0; k < ec.size(); ++k) {
    const double ratio = ec[k] / ef[k];
    std::printf("%s, r = %g m: h = %.3g m %.3f %%, h = %.3g m %.3f %%: %.1f-fold (observed order %.1f)\n",
                source_radius_m > 0 ? "Gaussian load" : "point force", fine.input.receiver_distances_m[k],
                coarse.input.size_m, 100 * ec[k], fine.input.size_m, 100 * ef[k], ratio, std::log2(ratio));
    EXPECT_GE(ratio, 8.0);
    EXPECT_LT(ef[k], fine_level[k]);
  }
}

}  // namespace

// Measured: 25.65 / 8.57 % on the coarse grid, 0.58 / 0.17 % on the fine one (44- and 50-fold).
TEST(SemLayeredConvergence, PointForceErrorFallsEightFoldWhenTheElementSizeHalves) {
  check_convergence(0, {0.0070, 0.0021});
}

// Measured: 3.75 / 4.98 % on the coarse grid, 0.06 / 0.08 % on the fine one (about 60-fold). The point force's
// fine-grid error at 4 m is ten times this: there the singular load, not the waves, limits it.
TEST(SemLayeredConvergence, GaussianLoadErrorFallsEightFoldWhenTheElementSizeHalves) {
  check_convergence(1.5, {0.0008, 0.0010});
}
