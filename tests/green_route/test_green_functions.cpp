// The Green's functions themselves: the pulse's band (flat to f_pass within its ripple, below it beyond
// f_stop); the symmetry G(x) = G(-x) of the vertical response to a vertical load (odd for u_x), in the model
// and in the stored functions of the load on an element edge; a standing load convolved with them equals
// the same model stepped under it. (Loads inside elements: the patch's split into node line loads is
// test_patch_forces', the convolution's class and mirror bookkeeping test_convolution_lattice's; this small
// box's borders break its invariance under a shift by one of its 10.8 m elements, so it is no reference for
// them: the full-size comparison is bench_green's.)
#include "green_cases.hpp"

#include <sstream>

#include "ground_setup.hpp"
#include "roadvib/green/convolution.hpp"
#include "roadvib/green/pulse.hpp"
#include "roadvib/green/track_green_run.hpp"
#include "roadvib/sem/box_receivers.hpp"
#include "roadvib/sem/gll.hpp"

using namespace roadvib;
using namespace roadvib::test;

namespace {

/// The small ground of these tests (the validation soil and road, 8 Hz) around x = -a..a + margins.
sem::GroundModel symmetric_model(double a, bool road) {
  stages::GroundCase c = small_green_case({}, "unused", road);
  sem::GroundModelSpec ms;
  ms.soil = stages::soil_materials(c.soil, c.eta_f);
  if (road)
    for (std::size_t i = 0; i < c.road.size(); ++i)
      ms.road.push_back({c.road[i].thickness_m, fem::Material::from_moduli(c.road[i].name, c.road[i].young_modulus(),
                                                                          c.road[i].poisson_ratio(), c.road[i].rho_kg_m3, 0, "r")});
  ms.x_min_m = -a - 6, ms.x_max_m = a + 6, ms.y_min_m = -20, ms.y_max_m = 9, ms.depth_m = 16;
  ms.fmax_hz = 8, ms.x_lattice_origin_m = 0.0;
  return sem::build_ground_model(ms);
}

}  // namespace

TEST(GreenPulse, FlatToFPassStopsBeyondFStop) {
  const auto p = green::design_pulse(10, 15, 1e-3);
  EXPECT_GT(p.half_length_s, 0.05);
  for (double f = 0; f <= 10; f += 0.25) EXPECT_NEAR(green::pulse_gain(p, 1e-4, f), 1.0, 1.2e-3) << f << " Hz";
  for (double f = 15; f <= 60; f += 0.5) EXPECT_LT(green::pulse_gain(p, 1e-4, f), 1.2e-3) << f << " Hz";
  EXPECT_NEAR(green::pulse_gain(p, 1e-4, 12.5), 0.5, 0.05) << "the cut-off midway";
}

TEST(GreenFunctions, VerticalResponseIsEvenInXAndTheAlongXComponentOdd) {
  const auto model = symmetric_model(10, true);
  const auto steps = sem::plan_ground_steps(model, 0, true, 64);
  const auto pulse = green::design_pulse(8, 12);
  std::vector<std::pair<std::size_t, double>> unit;
  sem::add_patch_forces(model.box, -0.1, 0.1, 1 - 0.125, 1 + 0.125, 1.0, unit);
  sem::GroundRunCase rc;
  rc.steps = steps, rc.dt_s = steps.dt_s, rc.duration_s = 1.2, rc.ramp_s = 0, rc.progress = false;
  for (double x : {3.3, 7.9})
    for (double s : {1.0, -1.0}) rc.receivers.push_back({fmt::format("x{}", s * x), {s * x, -8, 0}});
  std::ostringstream log;
  const auto res = sem::run_ground_loaded(
      model,
      [&](double t, std::vector<std::pair<std::size_t, double>>& f) {
        const double p = green::pulse_value(pulse, t - 0.3);
        for (const auto& [d, v] : unit) f.emplace_back(d, p * v);
      },
      rc, log);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t plus = 2 * k, minus = 2 * k + 1;
    for (int comp : {3, 4, 5}) {  // vx, vy, vz
      const auto& a = res.recorder.series(plus, comp);
      const auto& b = res.recorder.series(minus, comp);
      const double sign = comp == 3 ? -1 : 1;
      double num = 0, den = 0;
      for (std::size_t i = 0; i < a.size(); ++i) num += (a[i] - sign * b[i]) * (a[i] - sign * b[i]), den += a[i] * a[i];
      ASSERT_GT(den, 0);
      EXPECT_LT(std::sqrt(num / den), 1e-6) << "component " << comp << " at |x| = " << rc.receivers[plus].second[0];
    }
  }
}

TEST(GreenFunctions, ConvolvedStandingLoadEqualsTheRunInTheSameModel) {
  // One model: the Green's functions of the track y = 1 m, then the same model stepped directly under a
  // wheel standing at x = 0 on that track with a force history (a 2 Hz and a 5 Hz burst, switched on by the
  // ramp). The convolution must give the run's receivers in the band below f_max / 2: this checks the pulse's
  // unit area, the lag bookkeeping, the block means, the ramp and the patch's nodal loads on the lattice.
  // The viscous-spring boundary, as the stage sets it for a sustained load (dashpots alone would let the
  // weight drive the model at a constant velocity); the functions last longer than the run, so that no tail
  // is cut.
  auto model = symmetric_model(6, true);
  model.box.set_boundary_springs({0.0, 0.0, 0.0});
  const auto steps = sem::plan_ground_steps(model, 0, true, 64);
  green::TrackGreenRun spec;
  spec.track_y_m = 1, spec.receiver_distance_m = {2, 8, 14}, spec.x_max_m = 4, spec.duration_s = 2.5;
  spec.pulse = green::design_pulse(8, 12), spec.fmax_hz = 8, spec.output_dt_s = steps.dt_s;
  spec.run.steps = steps, spec.run.dt_s = steps.dt_s, spec.run.progress = false;
  std::ostringstream log;
  const auto g = green::run_track_green(model, spec, log);
  ASSERT_EQ(g.n_classes(), 3u);  // order 4: classes 0, 1, 2 (3 is the mirror of 1)
  // The load on the edge x = 0 (class 0): the stored vertical response even in x, u_x odd.
  const std::size_t E = g.x_edges_m.size() - 1;
  for (std::size_t i = 1; i <= E; ++i)
    for (std::size_t comp : {3, 5}) {
      const float *a = g.series(0, 1, E + i, comp), *b = g.series(0, 1, E - i, comp);
      const double sign = comp == 3 ? -1 : 1;
      double num = 0, den = 0;
      for (std::size_t q = 0; q < g.n_t; ++q) num += (a[q] - sign * b[q]) * (a[q] - sign * b[q]), den += a[q] * a[q];
      EXPECT_LT(std::sqrt(num / den), 1e-5) << "class 0, x = +-" << g.x_m[E + i] << " m, component " << comp;
    }
  auto force = [](double t) {
    return 2e4 * std::exp(-2 * t) * std::sin(2 * M_PI * 2 * t) + 8e3 * std::exp(-3 * t) * std::sin(2 * M_PI * 5 * t) + 3e4;
  };
  sem::WheelForces f;
  f.source = "standing wheel", f.per_wheel = true;
  sem::WheelForceHistory w;
  for (int i = 0; i <= 2500; ++i) {
    const double t = 1e-3 * i;
    f.t_s.push_back(t), w.x_m.push_back(0), w.y_m.push_back(1), w.F_N.push_back(force(t));
    w.F_static_N.push_back(3e4), w.F_dynamic_N.push_back(force(t) - 3e4);
  }
  f.wheels = {w};
  green::ConvolutionCase cc;
  cc.t_begin_s = 0, cc.duration_s = 2.4, cc.ramp_s = 0.5, cc.receiver_names = {"d2m", "d8m", "d14m"};
  const Table conv = green::convolve({&g}, f, cc);
  // The same model stepped under the standing wheel.
  std::vector<std::pair<std::size_t, double>> unit;
  sem::add_patch_forces(model.box, -0.1, 0.1, 1 - 0.125, 1 + 0.125, 1.0, unit);
  sem::GroundRunCase rc;
  rc.steps = steps, rc.dt_s = steps.dt_s, rc.duration_s = 2.4, rc.ramp_s = 0.5, rc.progress = false;
  rc.record_block = int(std::lround(g.dt_s / steps.dt_s));
  for (double d : spec.receiver_distance_m) rc.receivers.push_back({fmt::format("d{:g}m", d), {0, -d, model.surface_z_m(-d)}});
  const auto res = sem::run_ground_loaded(
      model, [&](double t, std::vector<std::pair<std::size_t, double>>& out) {
        for (const auto& [d, v] : unit) out.emplace_back(d, force(t) * v);
      },
      rc, log);
  const Table direct = res.recorder.table();
  ASSERT_EQ(column(conv, "t_s").size(), column(direct, "t_s").size());
  for (std::size_t i = 0; i < column(direct, "t_s").size(); i += 100)
    EXPECT_NEAR(column(conv, "t_s")[i], column(direct, "t_s")[i], 1e-9);
  // Below f_pass / 2, where both the pulse (ripple 0.1 %) and the comparison's low-pass are flat; what is
  // left (0.5 % at 8 m in v_y) is the first arrivals' onset, filtered by the pulse in one and not the other.
  // u_x is zero on the line x = 0 by symmetry in both (the box is symmetric about it): vy and vz are held.
  const auto cmp = compare_band(conv, direct, {"d2m", "d8m", "d14m"}, 8, 0.5);
  std::printf("standing load, same model: relative L2 vy %.4f %%, vz %.4f %%, PPV_z %.4f %%\n", 100 * cmp.l2_component[1],
              100 * cmp.l2_component[2], 100 * cmp.ppv_z);
  for (const char* r : {"d2m", "d8m", "d14m"}) {
    const auto one = compare_band(conv, direct, {r}, 8, 0.5);
    std::printf("  %s: vx %.4f %%, vy %.4f %%, vz %.4f %%\n", r, 100 * one.l2_component[0], 100 * one.l2_component[1],
                100 * one.l2_component[2]);
  }
  EXPECT_LT(cmp.l2_component[1], 0.005);
  EXPECT_LT(cmp.l2_component[2], 0.005);
  EXPECT_LT(cmp.ppv_z, 0.001);
}
