// The convolution's bookkeeping along x, on synthetic Green's functions of a model that is invariant under
// every shift and mirror: each stored series is a unit spike at zero lag whose amplitude is a polynomial
// f(d) of the offset d = receiver - load (x components odd in d, y and z even, degree <= N). The tyre
// patch's consistent nodal loads reproduce such a polynomial exactly, so the convolution must return, at
// every sample, the force times the mean of f over the patch (a closed form): each node's load class, its
// recording edge and, for the classes above N/2, the mirror image and the x components' sign.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "roadvib/green/convolution.hpp"
#include "roadvib/sem/gll.hpp"

using namespace roadvib;

namespace {

constexpr double kHl = 0.1;  // half the patch's length, m

/// Component c's amplitude at offset d: x odd, y and z even, z of degree 4 (= the elements' order).
double f(std::size_t c, double d) {
  switch (c % 3) {
    case 0: return d - 0.05 * d * d * d;
    case 1: return 0.5 + d * d;
    default: return 2 - 0.3 * d * d + 0.01 * d * d * d * d;
  }
}

/// The mean of f(c, d) over d in [s - hl, s + hl] (the patch seen from the receiver), in closed form.
double patch_mean(std::size_t c, double s) {
  const double m2 = s * s + kHl * kHl / 3, m3 = s * s * s + s * kHl * kHl,
               m4 = s * s * s * s + 2 * s * s * kHl * kHl + kHl * kHl * kHl * kHl / 5;
  switch (c % 3) {
    case 0: return s - 0.05 * m3;
    case 1: return 0.5 + m2;
    default: return 2 - 0.3 * m2 + 0.01 * m4;
  }
}

}  // namespace

TEST(ConvolutionLattice, PatchesAnywhereMapToTheirNodesClassesAndMirrorImages) {
  const int N = 4;
  const double h = 1.3, dtg = 0.01;
  const std::size_t E = 5;
  green::TrackGreen g;
  g.order = N, g.track_y_m = 1, g.patch_length_m = 2 * kHl, g.patch_width_m = 0.25;
  const auto gll = sem::make_gll(N);
  for (std::size_t e = 0; e <= E; ++e) g.x_edges_m.push_back(double(e) * h);
  for (std::size_t i = 0; i <= 2 * E; ++i) g.x_m.push_back((double(i) - double(E)) * h);
  for (std::size_t a = 0; a < green::load_classes(N); ++a) g.load_x_m.push_back(0.5 * (gll.x[a] + 1) * h);
  g.receiver_distance_m = {2}, g.receiver_z_m = {0};
  g.dt_s = dtg, g.step_dt_s = dtg, g.lag0 = 5, g.n_t = 11, g.x_max_m = double(E) * h;
  g.data.assign(g.n_classes() * g.n_x() * green::kGreenComponents * g.n_t, 0.0f);
  for (std::size_t a = 0; a < g.n_classes(); ++a)
    for (std::size_t i = 0; i < g.n_x(); ++i)
      for (std::size_t c = 0; c < green::kGreenComponents; ++c)
        g.series(a, 0, i, c)[g.lag0] = float(f(c, g.x_m[i] - g.load_x_m[a]) / dtg);

  // Two wheels on the track, one passing the receiver line (x = 0.4 m) and one behind it, 1 ms samples.
  sem::WheelForces forces;
  forces.source = "synthetic", forces.per_wheel = true;
  forces.wheels.resize(2);
  for (int k = 0; k <= 1500; ++k) {
    const double t = 1e-3 * k;
    forces.t_s.push_back(t);
    for (std::size_t w = 0; w < 2; ++w) {
      auto& wh = forces.wheels[w];
      wh.x_m.push_back(-3.7 - 2.1 * double(w) + 4.9 * t), wh.y_m.push_back(1);
      wh.F_N.push_back(1000 + 100 * t + 300 * double(w)), wh.F_static_N.push_back(1000), wh.F_dynamic_N.push_back(0);
    }
  }
  green::ConvolutionCase cc;
  cc.t_begin_s = 0, cc.duration_s = 1.2, cc.ramp_s = 0, cc.receiver_x_m = 0.4, cc.receiver_names = {"r"};
  cc.progress = false;
  const Table out = green::convolve({&g}, forces, cc);
  const auto& t = out.data[out.column("t_s")];
  ASSERT_GT(t.size(), 100u);
  const char* names[9] = {"r_ux_m", "r_uy_m", "r_uz_m", "r_vx_m_s", "r_vy_m_s", "r_vz_m_s", "r_ax_m_s2", "r_ay_m_s2", "r_az_m_s2"};
  double worst = 0;
  for (std::size_t c = 0; c < green::kGreenComponents; ++c) {
    const auto& u = out.data[out.column(names[c])];
    for (std::size_t n = 0; n < t.size(); ++n) {
      double expected = 0;
      for (std::size_t w = 0; w < 2; ++w) {
        const double xw = forces.wheels[w].x_m[0] + 4.9 * t[n];
        expected += (1000 + 100 * t[n] + 300 * double(w)) * patch_mean(c, cc.receiver_x_m - xw);
      }
      worst = std::max(worst, std::abs(u[n] - expected) / 5000.0);
      ASSERT_NEAR(u[n], expected, 1e-5 * 5000) << names[c] << " at t = " << t[n] << " s";
    }
  }
  std::printf("largest difference from the closed form: %.2e of the force scale\n", worst);
}
