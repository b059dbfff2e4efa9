// Plane P wave in a soil column of spectral elements (roller side faces: symmetry on all four, absorbing
// bottom, uniform traction pulse on top): (1) undamped, the wave keeps its amplitude and travels at Cp;
// (2) with C = beta K the spectral amplitude ratio between two depths d apart matches the closed form of a
// Kelvin-Voigt medium, |U2 / U1| = exp(-Im(k) d), k = omega sqrt(rho / (M (1 + i omega beta))), M = rho Cp^2,
// i.e. a loss factor eta(f) = 2 pi f beta (paper eqs. 1-3); (3) with the
// band-limited damping (cut-off f_c) the ratio matches the closed form of its complex modulus
// M (1 + i omega beta H), H = (1 + 3 x^2 - 2 i x^3) / (1 + x^2)^2, x = omega T, T = 2 tau = 1 / (pi f_c)
// (explicit_stepper.hpp), is Kelvin-Voigt inside the band, and runs on a stable step several times the
// Kelvin-Voigt one.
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
  // f_c = 8 f_max as ground_response sets it, f_max = 25 Hz here.
  const double z1 = -10, z2 = -40, beta = 1e-3, fc = 200, tau = 1 / (2 * std::numbers::pi * fc);
  double dt_band = 0, dt_kv = 0;
  const auto c = run_column(beta, z1, z2, tau, &dt_band);
  const auto kvc = run_column(beta, z1, z2, 0, &dt_kv);
  std::printf("explicit step: Kelvin-Voigt %.3g s, band-limited at %g Hz %.3g s (x %.2f)\n", dt_kv, fc, dt_band, dt_band / dt_kv);
  EXPECT_GT(dt_band, 2 * dt_kv);
  const double rho = 1900, M = rho * 300.0 * 300.0;
  const auto k_of = [&](double w, cd h) { return w * std::sqrt(rho / (M * (1.0 + cd(0, w * beta) * h))); };
  for (double f : {8.0, 15.0, 25.0}) {
    const double w = 2 * std::numbers::pi * f;
    // The two stages' response as updated (explicit_stepper.hpp): L = (1 - e) / (1 - e z^-1), z = exp(i omega dt),
    // e = exp(-dt / T), H = 2 L - L^2, against the Kelvin-Voigt run's H = 1 (both lag by the same half step).
    const double e = std::exp(-dt_band / (2 * tau));
    const cd l = (1 - e) / (1.0 - e * std::exp(cd(0, -w * dt_band))), h = 2.0 * l - l * l;
    const cd k_band = k_of(w, h), k_kv = k_of(w, 1);
    const cd predicted = std::exp(cd(0, -1) * (k_band - k_kv) * 30.0);  // band-limited over Kelvin-Voigt, over 30 m
    const cd ratio = dft(c.t, c.v2, f) / dft(c.t, c.v1, f), ratio_kv = dft(kvc.t, kvc.v2, f) / dft(kvc.t, kvc.v1, f);
    const double got = std::abs(ratio / ratio_kv), phase = std::arg(ratio / ratio_kv);
    // One low-pass stage of tau would stiffen the modulus by omega beta (omega tau): a phase of
    // omega beta (omega tau) / 2 of omega d / Cp over d = 30 m.
    const double one_stage = w * beta * w * tau / 2 * w * 30 / 300;
    std::printf("f = %4.1f Hz: over 30 m, band-limited against Kelvin-Voigt: amplitude %.5f (the filter's closed form "
                "%.5f), phase %.2e rad (closed form %.2e; one low-pass stage: %.2e)\n",
                f, got, std::abs(predicted), phase, std::arg(predicted), one_stage);
    EXPECT_NEAR(got / std::abs(predicted), 1.0, 0.01) << f;
    EXPECT_LT(std::abs(phase), 0.5 * one_stage) << f;
    // Inside the band the model is the paper's: within 1 % of Kelvin-Voigt up to f_c / 13.
    if (f < 16) {
      EXPECT_NEAR(got, 1.0, 0.01) << f;
    }
  }
}
