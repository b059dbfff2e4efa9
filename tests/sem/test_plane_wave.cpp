// Plane P wave in a soil column of spectral elements (roller side faces: symmetry on all four, absorbing
// bottom, uniform traction pulse on top): (1) undamped, the wave keeps its amplitude and travels at Cp;
// (2) with C = beta K the spectral amplitude ratio between two depths d apart matches the closed form of a
// Kelvin-Voigt medium, |U2 / U1| = exp(-Im(k) d), k = omega sqrt(rho / (M (1 + i omega beta))), M = rho Cp^2,
// i.e. a loss factor eta(f) = 2 pi f beta (paper eqs. 1-3); (3) with the
// band-limited damping (cut-off f_c) the ratio matches the closed form of its complex modulus
// M (1 + i omega beta / (1 + i omega tau)), tau = 1 / (2 pi f_c), is Kelvin-Voigt well inside the band,
// and runs on a stable step several times the Kelvin-Voigt one.
#include <cmath>
#include <complex>
#include <gtest/gtest.h>
#include <numbers>

#include "roadvib/ground/ricker.hpp"
#include "roadvib/sem/box_receivers.hpp"
#include "roadvib/sem/point_load_box.hpp"

using namespace roadvib;
using namespace roadvib::sem;
using cd = std::complex<double>;

namespace {

struct Column {
  std::vector<double> t;
  std::vector<double> v1, v2;  // vertical velocity at the two depths
};

Column run_column(double beta, double z1, double z2, double tau = 0, double* dt_out = nullptr) {
  BoxGrid g;
  g.order = 4;
  g.x_m = {0, 1};
  g.y_m = {0, 1};
  g.z_m = partition(-90, 0, 2.0);
  g.faces = {Face::symmetry, Face::symmetry, Face::symmetry, Face::symmetry, Face::absorbing};
  const auto soil = fem::Material::from_speeds("soil", 150, 300, 1900, beta, "soil");
  const ElasticBox box(g, {soil}, std::vector<std::uint16_t>(g.n_elements(), 0));
  const double lmax = max_eigenvalue(box);
  ExplicitStepper s(box, 0.9 * stable_step_s(box, 1.05 * lmax, tau), lmax, tau);
  if (dt_out) *dt_out = s.dt();
  ground::ReceiverRecorder rec({locate_receiver(box, "a", {0.5, 0.5, z1}), locate_receiver(box, "b", {0.5, 0.5, z2})});
  // Uniform pressure p(t) on the top face: consistent nodal forces p w_a w_b (GLL area weights).
  std::vector<std::pair<std::size_t, double>> f;
  std::vector<double> area;
  const auto& w = box.gll().w;
  for (int b = 0; b <= 4; ++b)
    for (int a = 0; a <= 4; ++a) {
      f.emplace_back(ElasticBox::dof(g.node(std::size_t(a), std::size_t(b), g.nzn() - 1), 2), 0.0);
      area.push_back(w[a] * w[b] / 4);
    }
  const double f0 = 15, t0 = 0.1;
  while (s.t() < 0.1 + 2 * 0.1 + (-z2 + 5) / 300) {
    const double p = ground::ricker(s.t(), f0, t0, 1000);
    for (std::size_t i = 0; i < f.size(); ++i) f[i].second = -p * area[i];
    s.step(f);
    record_step(rec, s);
  }
  return {rec.t_s(), rec.series(0, 5), rec.series(1, 5)};
}

cd dft(const std::vector<double>& t, const std::vector<double>& v, double f) {
  cd s = 0;
  const double dt = t[1] - t[0];
  for (std::size_t i = 0; i < t.size(); ++i) s += v[i] * std::exp(cd(0, -2 * std::numbers::pi * f * t[i])) * dt;
  return s;
}

}  // namespace

TEST(SemPlaneWave, UndampedWaveKeepsAmplitudeAndSpeed) {
  const double z1 = -10, z2 = -40;
  const auto c = run_column(0, z1, z2);
  for (double f : {8.0, 15.0, 25.0}) {
    const cd u1 = dft(c.t, c.v1, f), u2 = dft(c.t, c.v2, f);
    EXPECT_NEAR(std::abs(u2 / u1), 1.0, 2e-3) << f;
    // Phase delay over 30 m: omega d / Cp.
    double phase = std::arg(u1 / u2);
    const double expect = 2 * std::numbers::pi * f * 30 / 300;
    phase += 2 * std::numbers::pi * std::round((expect - phase) / (2 * std::numbers::pi));
    EXPECT_NEAR(phase / expect, 1.0, 1e-3) << f;
  }
}

TEST(SemPlaneWave, StiffnessProportionalDampingDecayMatchesKelvinVoigt) {
  const double z1 = -10, z2 = -40, beta = 1e-3;
  const auto c = run_column(beta, z1, z2);
  const double rho = 1900, M = rho * 300.0 * 300.0;
  for (double f : {8.0, 15.0, 25.0}) {
    const double w = 2 * std::numbers::pi * f;
    const cd k = w * std::sqrt(rho / (M * cd(1, w * beta)));
    const double expect = std::exp(-std::abs(k.imag()) * 30);
    const double got = std::abs(dft(c.t, c.v2, f) / dft(c.t, c.v1, f));
    std::printf("f = %4.1f Hz: loss factor 2 pi f beta = %.4f, amplitude ratio over 30 m %.5f (closed form %.5f)\n", f,
                w * beta, got, expect);
    EXPECT_NEAR(got / expect, 1.0, 0.01) << f;
  }
}

TEST(SemPlaneWave, BandLimitedDampingMatchesItsModulusAndKelvinVoigtInBand) {
  const double z1 = -10, z2 = -40, beta = 1e-3, fc = 150, tau = 1 / (2 * std::numbers::pi * fc);
  double dt_band = 0, dt_kv = 0;
  const auto c = run_column(beta, z1, z2, tau, &dt_band);
  (void)run_column(beta, z1, z1 + 1, 0, &dt_kv);
  std::printf("explicit step: Kelvin-Voigt %.3g s, band-limited at %g Hz %.3g s (x %.2f)\n", dt_kv, fc, dt_band, dt_band / dt_kv);
  EXPECT_GT(dt_band, 2 * dt_kv);
  const double rho = 1900, M = rho * 300.0 * 300.0;
  for (double f : {8.0, 15.0, 25.0}) {
    const double w = 2 * std::numbers::pi * f;
    const cd k_band = w * std::sqrt(rho / (M * (1.0 + cd(0, w * beta) / cd(1, w * tau))));
    const cd k_kv = w * std::sqrt(rho / (M * cd(1, w * beta)));
    const double expect = std::exp(-std::abs(k_band.imag()) * 30), kv = std::exp(-std::abs(k_kv.imag()) * 30);
    const double got = std::abs(dft(c.t, c.v2, f) / dft(c.t, c.v1, f));
    std::printf("f = %4.1f Hz: amplitude ratio over 30 m %.5f (band-limited closed form %.5f, Kelvin-Voigt %.5f)\n", f, got,
                expect, kv);
    EXPECT_NEAR(got / expect, 1.0, 0.01) << f;
    // Well inside the band the model is the paper's: at 8 Hz (f / f_c = 0.05) within 1 % of Kelvin-Voigt.
    if (f < 10) {
      EXPECT_NEAR(got / kv, 1.0, 0.01) << f;
    }
  }
}
