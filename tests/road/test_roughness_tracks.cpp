// Two coherent ISO 8608 roughness tracks (make_road with RoughnessTracks::two): the closed-form isotropic
// coherence against a quadrature of its defining integral; the sample coherence and auto-spectra of generated
// profiles (Hann-windowed FFT of z_L(x), z_R(x) on a long grid, averaged over 20 seeds and over the frequencies
// of each octave band) against the model and ISO 8608; the left track identical to the single track; one-track
// mode identical under both sides; the table for the right track.
#include <gtest/gtest.h>
#include <fftw3.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "roadvib/common/error.hpp"
#include "roadvib/road/road_tracks.hpp"

using namespace roadvib::road;
using std::numbers::pi;

namespace {

RoughnessSpec two_track_spec(char cls, std::uint64_t seed, int n_waves) {
  RoughnessSpec s;
  s.iso_class = cls;
  s.seed = seed;
  s.n_waves = n_waves;
  s.tracks = RoughnessTracks::two;
  return s;
}

Road flat_road(const RoughnessSpec& r, double b) {
  ProfileSpec s;
  s.kind = "flat";
  s.roughness = r;
  return make_road(s, b);
}

// Composite Simpson rule of f over [a, c] with n (even) intervals.
template <class F>
double simpson(F f, double a, double c, int n) {
  const double h = (c - a) / n;
  double s = f(a) + f(c);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

}  // namespace

// The isotropic coherence from its definition, independently of the Bessel function: with kappa = k t,
// gamma(u) = int_0^inf (1 + t^2)^-3/2 cos(u t) dt / int_0^inf (1 + t^2)^-3/2 dt, the denominator being 1.
// Simpson over [0, 2000] (h = 0.005); the tail beyond T is below 1/(2 T^2) = 1.25e-7.
TEST(RoughnessTracks, IsotropicCoherenceMatchesItsDefiningIntegral) {
  for (double u : {0.1, 0.5, 1.25, 3.0, 6.0}) {
    const double num =
        simpson([u](double t) { return std::cos(u * t) / std::pow(1.0 + t * t, 1.5); }, 0.0, 2000.0, 400000);
    const double b = 1.7, n = u / (2 * pi * b);
    EXPECT_NEAR(isotropic_coherence(n, b), num, 1e-6) << "u = " << u;
  }
  EXPECT_EQ(isotropic_coherence(0.0, 2.0), 1.0);
  EXPECT_EQ(isotropic_coherence(0.3, 0.0), 1.0);
  EXPECT_NEAR(isotropic_coherence(1.0 / (2 * pi), 1.0), 0.6019, 1e-4);  // u K_1(u) at u = 1: K_1(1) = 0.60191
  EXPECT_THROW(isotropic_coherence(-0.1, 2.0), roadvib::InputError);
}

// THE CHECK. b = 2.0 m (truck track), class C, band 0.011 .. 2.83 cycle/m, 1000 waves (dn = 2.819e-3 cycle/m),
// 20 seeds. Each track sampled at dx = 0.15 m (Nyquist 3.33 cycle/m) over N = 16384 points (X = 2458 m, so
// neighbouring waves are X dn = 6.9 FFT bins apart, the Hann main lobe +-2 bins). Spectra per bin:
// S_AB,k = 2 Z_A,k conj(Z_B,k) / (N sum w^2); band sums over the bins of each octave band, summed over seeds.
// Octave bands: 0.011 * 2^j .. 0.011 * 2^(j+1) cycle/m, j = 0..7 (the last to 2.83), each edge rounded to the
// nearest boundary n_min + c dn between synthesis waves, so that no wave's window lobe is split by an edge.
//
// Coherence: sample squared coherence C2 = |sum S_LR|^2 / (sum S_LL sum S_RR) against the model's band
// coherence gamma_band^2 = (int gamma G dn / int G dn)^2 over the band (Simpson on the closed form, G ~ n^-2:
// the expected value of the same ratio of band sums). Tolerance: |C2 - gamma_band^2| <= 0.05 max(gamma_band^2,
// 0.25), i.e. RELATIVE 5 % where gamma_band^2 >= 0.25 and ABSOLUTE 0.0125 (5 % of 0.25) where it is smaller.
// Why: the estimator's own error is the quadrature term (sum w s_i sqrt(1 - gamma_i^2))^2 / (sum w)^2 >= 0,
// mean (1 - gamma^2)/M and standard deviation sqrt(2) (1 - gamma^2)/M with M = (sum w)^2 / sum w^2 the
// effective number of waves x seeds in the band (w = G(n_i)); bias + 3 sigma = 5.2 (1 - gamma^2)/M stays below
// the tolerance in every band: at most 0.61 of it, in the fourth octave (M = 545, gamma^2 = 0.17); M = 69 in the
// first (gamma^2 = 0.92), 8600 in the last. The test can fail: independent tracks give C2 ~ 1/M in the first
// octaves, identical or coherently phase-shifted tracks C2 ~ 1 in the last.
//
// Auto-spectra: sum S_LL and sum S_RR per band (mean over seeds) against the ISO 8608 band integral
// iso8608_band_variance_m2 within 2 %: the synthesis puts G_d(n_i) dn at each cell's midpoint, short of the
// cell's integral by (dn / 2 n_i)^2 <= 1.3 % (first cell); the Hann window leaks about 1e-4 of a wave's power
// past an edge 3.5 bins away.
TEST(RoughnessTracks, SampleCoherenceAndAutoSpectraMatchModelInOctaveBands) {
  const double b = 2.0, dx = 0.15;
  const int N = 16384, n_seeds = 20, n_waves = 1000;
  const char cls = 'C';
  const RoughnessSpec base = two_track_spec(cls, 1, n_waves);
  const double n_min = base.n_min_cycle_m, n_max = base.n_max_cycle_m, dn = (n_max - n_min) / n_waves;
  const double X = N * dx;
  std::vector<double> edges;
  for (int j = 0; j <= 8; ++j) {
    const double e = j == 8 ? n_max : n_min * std::pow(2.0, j);
    edges.push_back(n_min + std::round((e - n_min) / dn) * dn);
  }
  const int nb = static_cast<int>(edges.size()) - 1;

  std::vector<double> w(N), zl(N), zr(N);
  double w2 = 0;
  for (int j = 0; j < N; ++j) w[j] = 0.5 * (1.0 - std::cos(2 * pi * j / N)), w2 += w[j] * w[j];
  std::vector<std::complex<double>> ZL(N / 2 + 1), ZR(N / 2 + 1);
  fftw_plan pl = fftw_plan_dft_r2c_1d(N, zl.data(), reinterpret_cast<fftw_complex*>(ZL.data()), FFTW_ESTIMATE);
  fftw_plan pr = fftw_plan_dft_r2c_1d(N, zr.data(), reinterpret_cast<fftw_complex*>(ZR.data()), FFTW_ESTIMATE);
  std::vector<double> sll(nb, 0.0), srr(nb, 0.0);
  std::vector<std::complex<double>> slr(nb, 0.0);
  for (int seed = 1; seed <= n_seeds; ++seed) {
    RoughnessSpec r = base;
    r.seed = static_cast<std::uint64_t>(seed);
    const Road road = flat_road(r, b);
    const ProfilePtr left = road.under_wheel(1.0), right = road.under_wheel(-1.0);
    const double x0 = 37.0 * seed;  // a different stretch for each seed
    for (int j = 0; j < N; ++j) {
      zl[j] = w[j] * left->height_m(x0 + j * dx);
      zr[j] = w[j] * right->height_m(x0 + j * dx);
    }
    fftw_execute(pl);
    fftw_execute(pr);
    for (int k = 1; k < N / 2; ++k) {
      const double n = k / X;
      for (int i = 0; i < nb; ++i)
        if (n >= edges[i] && n < edges[i + 1]) {
          const double c = 2.0 / (N * w2);
          sll[i] += c * std::norm(ZL[k]);
          srr[i] += c * std::norm(ZR[k]);
          slr[i] += c * ZL[k] * std::conj(ZR[k]);
        }
    }
  }
  fftw_destroy_plan(pl);
  fftw_destroy_plan(pr);

  for (int i = 0; i < nb; ++i) {
    const double lo = edges[i], hi = edges[i + 1];
    const double num = simpson([b](double n) { return isotropic_coherence(n, b) / (n * n); }, lo, hi, 2000);
    const double den = simpson([](double n) { return 1.0 / (n * n); }, lo, hi, 2000);
    const double model = std::pow(num / den, 2);
    const double c2 = std::norm(slr[i]) / (sll[i] * srr[i]);
    EXPECT_NEAR(c2, model, 0.05 * std::max(model, 0.25))
        << "band " << lo << " .. " << hi << " cycle/m: sample gamma^2 " << c2 << ", model " << model;
    const double iso = iso8608_band_variance_m2(cls, lo, hi);
    EXPECT_NEAR(sll[i] / n_seeds / iso, 1.0, 0.02) << "left auto-spectrum, band " << lo << " .. " << hi;
    EXPECT_NEAR(srr[i] / n_seeds / iso, 1.0, 0.02) << "right auto-spectrum, band " << lo << " .. " << hi;
  }
}

// The left track of two is today's single track for the same seed (value for value); one-track mode puts
// that same track under both sides; the right track differs.
TEST(RoughnessTracks, LeftIsTheSingleTrackAndOneTrackModeIsIdenticalOnBothSides) {
  RoughnessSpec two = two_track_spec('D', 5, 200), one = two;
  one.tracks = RoughnessTracks::one;
  const ProfilePtr single = add_roughness(make_flat(), one);
  const Road road2 = flat_road(two, 1.6), road1 = flat_road(one, 1.6);
  EXPECT_TRUE(road2.two_tracks());
  EXPECT_FALSE(road1.two_tracks());
  EXPECT_EQ(road1.under_wheel(0.8), road1.under_wheel(-0.8));
  EXPECT_TRUE(road1.same_under_all(std::vector<double>{0.8, -0.8, 0.0}));
  EXPECT_FALSE(road2.same_under_all(std::vector<double>{0.8, -0.8}));
  double diff = 0;
  for (int i = 0; i < 2000; ++i) {
    const double x = -20.0 + 0.0731 * i;
    EXPECT_EQ(road2.under_wheel(0.8)->height_m(x), single->height_m(x));
    EXPECT_EQ(road2.under_wheel(0.8)->slope(x), single->slope(x));
    EXPECT_EQ(road1.under_wheel(0.8)->height_m(x), road1.under_wheel(-0.8)->height_m(x));
    EXPECT_EQ(road1.under_wheel(-0.8)->height_m(x), single->height_m(x));
    diff = std::max(diff, std::abs(road2.under_wheel(-0.8)->height_m(x) - single->height_m(x)));
  }
  EXPECT_GT(diff, 1e-3);
  EXPECT_NE(road2.describe().find("isotropic coherence"), std::string::npos) << road2.describe();
  EXPECT_NE(road2.under_wheel(-0.8)->describe().find("right track"), std::string::npos);
}

// The table for both tracks against exact summation: below 4e-6 of the summed amplitudes (Hermite error of
// one wave, (k dx)^4/384 at dx = 1/(32 n_max)), both tracks tabulated, exact outside the range; the right
// track's slope against a finite difference of its height.
TEST(RoughnessTracks, TableMatchesExactSumOnBothTracks) {
  RoughnessSpec s = two_track_spec('E', 9, 200);
  const Road exact = flat_road(s, 1.8);
  s.table_x_min_m = -10;
  s.table_x_max_m = 90;
  const Road tab = flat_road(s, 1.8);
  const double dn = (s.n_max_cycle_m - s.n_min_cycle_m) / s.n_waves;
  double amp_sum = 0;
  for (int i = 0; i < s.n_waves; ++i) amp_sum += std::sqrt(2 * iso8608_gd_m3('E', s.n_min_cycle_m + (i + 0.5) * dn) * dn);
  for (double y : {0.9, -0.9}) {
    const ProfilePtr t = tab.under_wheel(y), e = exact.under_wheel(y);
    double err = 0;
    for (int i = 0; i < 20000; ++i) {
      const double x = -10 + 100.0 * i / 20000 + 1.234e-3;
      err = std::max(err, std::abs(t->height_m(x) - e->height_m(x)));
    }
    EXPECT_LT(err, 4e-6 * amp_sum) << "y = " << y;
    EXPECT_GT(err, 0.0) << "the table is in use, y = " << y;
    for (double x : {-20.0, 95.0}) EXPECT_EQ(t->height_m(x), e->height_m(x));
    EXPECT_NE(t->describe().find("tabulated"), std::string::npos);
  }
  const ProfilePtr r = exact.under_wheel(-0.9);
  const double h = 1e-6;
  for (double x : {0.3, 7.7, 41.0}) EXPECT_NEAR(r->slope(x), (r->height_m(x + h) - r->height_m(x - h)) / (2 * h), 1e-7);
}
