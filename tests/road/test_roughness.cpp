// ISO 8608 roughness: class means against the ISO 8608 class limits, the spectrum (periodogram by FFTW)
// and the variance of synthetic profiles against the integral of G_d over the band, determinism by seed,
// the fade-in, slope against a finite difference.
#include <gtest/gtest.h>
#include <fftw3.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "roadvib/common/error.hpp"
#include "roadvib/road/roughness.hpp"

using namespace roadvib::road;

namespace {
std::vector<double> sample(const Profile& p, double x0, double dx, int n) {
  std::vector<double> z(n);
  for (int i = 0; i < n; ++i) z[i] = p.height_m(x0 + i * dx);
  return z;
}
double variance(const std::vector<double>& z) {
  double m = 0, v = 0;
  for (double x : z) m += x;
  m /= z.size();
  for (double x : z) v += (x - m) * (x - m);
  return v / z.size();
}
}  // namespace

namespace {

/// ISO 8608 class `cls`, seed, band n_min..n_max cycle/m, n waves.
RoughnessSpec spec(char cls, std::uint64_t seed, double n_min, double n_max, int n) {
  RoughnessSpec s;
  s.iso_class = cls;
  s.seed = seed;
  s.n_min_cycle_m = n_min;
  s.n_max_cycle_m = n_max;
  s.n_waves = n;
  return s;
}

}  // namespace

TEST(Roughness, ClassMeansAreGeometricMeansOfTheIso8608ClassLimits) {
  // ISO 8608:2016 table: lower/upper limits of G_d(n0) in 1e-6 m^3 for B..G; A's stated mean is 16
  // (upper limit 32), H's is 262144 (lower limit 131072).
  const double limits[] = {32, 128, 512, 2048, 8192, 32768, 131072};
  for (int k = 1; k <= 6; ++k)
    EXPECT_NEAR(iso8608_gd_n0_m3(static_cast<char>('A' + k)), std::sqrt(limits[k - 1] * limits[k]) * 1e-6,
                1e-18);
  EXPECT_NEAR(iso8608_gd_n0_m3('A'), 16e-6, 1e-20);
  EXPECT_NEAR(iso8608_gd_n0_m3('H'), 262144e-6, 1e-16);
  EXPECT_NEAR(iso8608_gd_m3('C', 1.0), 256e-6 * 0.01, 1e-18);  // (n/n0)^-2 at n = 10 n0
  EXPECT_THROW(iso8608_gd_n0_m3('I'), roadvib::InputError);
}

// Commensurate case: X dn is an even integer and n_min/dn an integer, so every wave is periodic over X and
// falls on an FFT bin. The one-sided periodogram summed over octave bands must equal the integral of G_d
// over each band: the only differences are the midpoint rule of the synthesis and the split of the edge
// waves, below 2 % with 950 waves (dn = 2e-3 cycle/m, 62 or more waves per octave).
TEST(Roughness, PeriodogramMatchesGdInOctaveBands) {
  const RoughnessSpec s = spec('C', 42, 0.1, 2.0, 950);
  const double dn = (s.n_max_cycle_m - s.n_min_cycle_m) / s.n_waves;  // 2e-3: n_min/dn = 50
  const double X = 2.0 / dn;  // 1000 m: n_i X = 101 + 2 i, one common period
  const int N = 16384;
  const double dx = X / N;  // 0.061 m: Nyquist 8.2 cycle/m
  auto p = add_roughness(make_flat(), s);
  std::vector<double> z = sample(*p, 0.0, dx, N);
  std::vector<std::complex<double>> Z(N / 2 + 1);
  fftw_plan plan = fftw_plan_dft_r2c_1d(N, z.data(), reinterpret_cast<fftw_complex*>(Z.data()), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  // one-sided PSD at n_k = k / X: G_k = 2 |Z_k|^2 dx / N; band power = sum G_k / X
  auto band_power = [&](double n1, double n2) {
    double s2 = 0;
    for (int k = 1; k < N / 2; ++k) {
      const double n = k / X;
      if (n >= n1 && n < n2) s2 += 2.0 * std::norm(Z[k]) * dx / N / X;
    }
    return s2;
  };
  for (double n1 : {0.125, 0.25, 0.5, 1.0}) {
    const double expect = iso8608_band_variance_m2('C', n1, 2 * n1);
    EXPECT_NEAR(band_power(n1, 2 * n1) / expect, 1.0, 0.02) << "octave " << n1;
  }
  EXPECT_LT(band_power(2.05, 7.0), 1e-6 * variance(z));  // nothing outside the band
  EXPECT_NEAR(variance(z) / iso8608_band_variance_m2('C', 0.1, 2.0), 1.0, 0.01);
}

// Non-commensurate, long profile: the sample variance over 3000 m matches the band integral. Cross terms
// between waves spaced dn decay as 1/(pi X dn) (X dn = 28), so 3 % covers them and the midpoint rule.
TEST(Roughness, VarianceOfLongProfileMatchesBandIntegral) {
  const RoughnessSpec s = spec('B', 3, 0.05, 2.0, 200);
  auto p = add_roughness(make_flat(), s);
  const auto z = sample(*p, 123.4, 0.05, 60000);
  EXPECT_NEAR(variance(z) / iso8608_band_variance_m2('B', 0.05, 2.0), 1.0, 0.03);
}

TEST(Roughness, SameSeedSameProfileOtherSeedOther) {
  RoughnessSpec s;
  s.iso_class = 'D';
  auto a = add_roughness(make_flat(), s), b = add_roughness(make_flat(), s);
  s.seed = 2;
  auto c = add_roughness(make_flat(), s);
  double diff = 0;
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(a->height_m(0.37 * i), b->height_m(0.37 * i));
    diff = std::max(diff, std::abs(a->height_m(0.37 * i) - c->height_m(0.37 * i)));
  }
  EXPECT_GT(diff, 1e-4);
}

TEST(Roughness, FadeInAddedToObstacleAndSlope) {
  RoughnessSpec s;
  s.iso_class = 'C';
  s.fade_in_start_m = 2.0;
  s.fade_in_length_m = 3.0;
  auto base = make_trapezoid(0.0, 0.054, 0.5, 0.7, 0.5);
  auto full_spec = s;
  full_spec.fade_in_length_m = 0;
  auto p = add_roughness(base, s), full = add_roughness(make_flat(), full_spec);
  for (double x : {-3.0, 0.25, 1.0, 1.99}) EXPECT_EQ(p->height_m(x), base->height_m(x));  // wheel starts clean
  for (double x : {5.0, 7.3, 20.0}) EXPECT_NEAR(p->height_m(x), full->height_m(x), 1e-15);
  EXPECT_NEAR(p->height_m(3.5), 0.5 * full->height_m(3.5), 1e-15);  // half way up the (1 - cos)/2 taper
  const double e = 1e-6;
  for (double x : {0.25, 2.5, 3.5, 4.9, 8.0})
    EXPECT_NEAR(p->slope(x), (p->height_m(x + e) - p->height_m(x - e)) / (2 * e), 1e-7) << x;
  EXPECT_DOUBLE_EQ(p->x_end_m(), base->x_end_m());
  EXPECT_NE(p->describe().find("class means"), std::string::npos);
}

// The optional table against exact summation: error below the stated 4e-6 of the summed wave amplitudes
// (Hermite error of one wave (k dx)^4/384 at dx = 1/(32 n_max)), identical outside the table.
TEST(Roughness, TableMatchesExactSum) {
  RoughnessSpec s;
  s.iso_class = 'E';
  s.seed = 9;
  auto exact = add_roughness(make_flat(), s);
  s.table_x_min_m = -10;
  s.table_x_max_m = 90;
  auto tab = add_roughness(make_flat(), s);
  const double dn = (s.n_max_cycle_m - s.n_min_cycle_m) / s.n_waves;
  double amp_sum = 0, slope_sum = 0;
  for (int i = 0; i < s.n_waves; ++i) {
    const double n = s.n_min_cycle_m + (i + 0.5) * dn, a = std::sqrt(2 * iso8608_gd_m3('E', n) * dn);
    amp_sum += a;
    slope_sum += a * 2 * std::numbers::pi * n;
  }
  double err = 0, serr = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = -10 + 100.0 * i / 20000 + 1.234e-3;
    err = std::max(err, std::abs(tab->height_m(x) - exact->height_m(x)));
    serr = std::max(serr, std::abs(tab->slope(x) - exact->slope(x)));
  }
  EXPECT_LT(err, 4e-6 * amp_sum);
  EXPECT_LT(serr, 1e-4 * slope_sum);  // slope of the cubic: (k dx)^3/(72 sqrt 3) ~ 1e-4 of each wave's slope
  EXPECT_GT(err, 0.0);                // the table is in use
  for (double x : {-20.0, 95.0}) EXPECT_EQ(tab->height_m(x), exact->height_m(x));
}

TEST(Roughness, BadInput) {
  RoughnessSpec s;
  auto item = [&](RoughnessSpec t) {
    try {
      add_roughness(make_flat(), t);
    } catch (const roadvib::InputError& e) {
      return e.item();
    }
    return std::string("(none)");
  };
  s.iso_class = 'Z';
  EXPECT_EQ(item(s), "iso_class");
  s = {};
  s.n_min_cycle_m = 0;
  EXPECT_EQ(item(s), "n_min_cycle_m");
  s = {};
  s.n_max_cycle_m = 0.001;
  EXPECT_EQ(item(s), "n_max_cycle_m");
  s = {};
  s.n_waves = 0;
  EXPECT_EQ(item(s), "n_waves");
  s = {};
  s.fade_in_length_m = -1;
  EXPECT_EQ(item(s), "fade_in_length_m");
}
