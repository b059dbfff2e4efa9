// The paper's ground model (layered road on layered soil, moving tyre loads) on the spectral-element box:
// - superposition: the displacement under a patch load moving at constant speed equals, within 2 %, the sum
//   of the responses to standing patch loads at sampled positions along its path (every 0.1 m), each weighted
//   by the hat function of the moving position (the system is linear; the standing responses come from the
//   same solver). The velocity differs more (16 % at 0 m): a load moving over the GLL nodes makes "grid
//   noise" at v / dx_GLL and its harmonics, above the resolved band, which the sampled path does not
//   reproduce; results are to be read below f_max (low-pass them there);
// - no drift: a standing load switched on smoothly leaves every receiver's velocity below 1 % of its peak
//   after the transient with the viscous-spring boundary, while pure dashpots keep it drifting;
// - patch test: with the road made of the soil's material, a linear displacement field gives zero force at
//   every node inside the body, across the road-soil interface and the layer interfaces;
// - a model without the road reproduces lamb's layered run on the same grid;
// - a lattice along x: equal elements through its origin in boxes of any x range.
#include <cmath>
#include <gtest/gtest.h>
#include <sstream>

#include <limits>

#include "roadvib/common/error.hpp"
#include "roadvib/ground/ricker.hpp"
#include "small_ground.hpp"
#include "roadvib/sem/ground_run.hpp"
#include "roadvib/sem/point_load_box.hpp"

using namespace roadvib;
using namespace roadvib::sem;

#ifndef DX
#define DX 0.1  // path sampling of the superposition test, m
#endif
namespace {

const auto soil1 = fem::Material::from_speeds("soil_layer_1", 130, 260, 1800, 0, "s1");
const auto soil2 = fem::Material::from_speeds("soil_halfspace", 250, 500, 1900, 0, "s2");

/// A small two-layer model; with the road (asphalt and base), or without it for the time-stepping tests
/// (the asphalt sets a ~30x smaller explicit step, which these checks of the load and the boundary do not need).
GroundModelSpec small_spec(bool road = true) {
  GroundModelSpec s = test::small_ground_spec(road, 0.0);
  s.x_min_m = -6, s.x_max_m = 6, s.y_min_m = -6, s.y_max_m = 4, s.depth_m = 6;
  return s;
}

std::vector<std::pair<std::string, std::array<double, 3>>> receivers(const GroundModel& m) {
  return {{"d0m", {0, 0, m.surface_z_m(0)}}, {"d3m", {0, -3, m.surface_z_m(-3)}}, {"d5m", {0, -5, 0}}};
}

double peak(const std::vector<double>& v, std::size_t from = 0) {
  double p = 0;
  for (std::size_t i = from; i < v.size(); ++i) p = std::max(p, std::abs(v[i]));
  return p;
}

/// A 50 kN patch load standing at the origin, switched on over 0.2 s, for 1.2 s.
GroundRunResult standing_load_run(const GroundModel& model, std::ostringstream& log) {
  AxleForces none;  // only the patch integration of MovingTyreLoads is used
  none.t_s = {0, 1};
  none.axles = {{{0, 0}, {0, 0}, {0, 0}, {0, 0}}};
  const MovingTyreLoads patch(model.box, none, {});
  GroundRunCase c;
  c.duration_s = 1.2, c.ramp_s = 0.2, c.progress = false, c.receivers = receivers(model);
  return run_ground_loaded(
      model, [&](double, auto& out) { patch.add_patch(-0.1, 0.1, -0.125, 0.125, 5e4, out); }, c, log);
}

}  // namespace

TEST(SemGroundModel, MovingLoadEqualsSumOfStandingLoads) {
  auto model = build_ground_model(small_spec(false));
  AxleForces none;  // only the patch integration of MovingTyreLoads is used here
  none.t_s = {0, 1};
  none.axles = {{{0, 0}, {0, 0}, {0, 0}, {0, 0}}};
  const MovingTyreLoads patch(model.box, none, {});
  const double F = 1e4, v = 10.0, x0 = -1.0, T = 0.2, dx = DX;  // 2 m of path in 0.2 s
  const int M = int(std::lround(v * T / dx));
  GroundRunCase c;
  c.duration_s = 0.24, c.ramp_s = 0, c.progress = false, c.receivers = receivers(model);
  c.dt_s = 0.9 * stable_step_s(model.box, 1.05 * max_eigenvalue(model.box));
  // The force: F (1 - cos) switched on over the first 0.05 s so that the load starts smoothly.
  auto amp = [&](double t) { return t < 0.05 ? F * 0.5 * (1 - std::cos(M_PI * t / 0.05)) : (t < T ? F : 0.0); };
  auto rect = [&](double xc, double f, std::vector<std::pair<std::size_t, double>>& out) {
    // A 1 m x 0.5 m patch: larger than the GLL spacing, so that its nodal forces vary smoothly with its
    // position and the hat-function sampling of the path converges quickly (error ~ dx^2).
    patch.add_patch(xc - 0.5, xc + 0.5, -0.25, 0.25, f, out);
  };
  std::ostringstream log;
  const auto moving = run_ground_loaded(
      model, [&](double t, auto& out) { if (t < T) rect(x0 + v * t, amp(t), out); }, c, log);
  // Standing loads at x_k = x0 + k dx with the hat weights of the moving position.
  std::vector<std::vector<double>> sum(3, std::vector<double>(moving.recorder.t_s().size(), 0.0));
  for (int k = 0; k <= M; ++k) {
    const double xk = x0 + k * dx;
    const auto r = run_ground_loaded(
        model,
        [&](double t, auto& out) {
          if (t >= T) return;
          const double s = (x0 + v * t - xk) / dx, w = std::max(0.0, 1 - std::abs(s));
          if (w > 0) rect(xk, w * amp(t), out);
        },
        c, log);
    for (int rr = 0; rr < 3; ++rr)
      for (std::size_t i = 0; i < sum[0].size(); ++i) sum[std::size_t(rr)][i] += r.recorder.series(std::size_t(rr), 2)[i];
  }
  for (std::size_t rr = 0; rr < 3; ++rr) {
    const auto& a = moving.recorder.series(rr, 2);
    double num = 0, den = 0;
    for (std::size_t i = 0; i < a.size(); ++i) num += (a[i] - sum[rr][i]) * (a[i] - sum[rr][i]), den += a[i] * a[i];
    std::printf("receiver %s: relative L2 difference moving vs sum of %d standing loads: %.3g (peaks %.4g, %.4g)\n",
                moving.recorder.receivers()[rr].name.c_str(), M + 1, std::sqrt(num / den), peak(a), peak(sum[rr]));
    EXPECT_LT(std::sqrt(num / den), 0.02);
  }
}

TEST(SemGroundModel, StandingLoadDoesNotDrift) {
  auto run = [](bool springs) {
    auto model = build_ground_model(small_spec(false));
    if (springs) model.box.set_boundary_springs({0, 0, 0});
    std::ostringstream log;
    return standing_load_run(model, log);
  };
  const auto with = run(true), without = run(false);
  const std::size_t tail = std::size_t(0.9 * double(with.recorder.t_s().size()));  // the last 0.12 s
  for (std::size_t r = 0; r < 3; ++r) {
    const double p = peak(with.recorder.series(r, 5)), late = peak(with.recorder.series(r, 5), tail);
    const double p0 = peak(without.recorder.series(r, 5)), late0 = peak(without.recorder.series(r, 5), tail);
    std::printf("%s: viscous-spring late/peak |vz| %.4f; dashpots only %.4f\n", with.recorder.receivers()[r].name.c_str(),
                late / p, late0 / p0);
    EXPECT_LT(late, 0.01 * p);
    EXPECT_GT(late0, 0.01 * p0);  // the drift the springs remove is real in this model
  }
}

TEST(SemGroundModel, StandingLoadOnTheRoadDoesNotDriftUnderLocalTimeStepping) {
  // The real configuration: the layered road on the soil, its elements substepped (Diaz-Grote LTS); 1.5 m
  // elements keep the test short.
  auto spec = small_spec(true);
  spec.size_m = 1.5;
  auto model = build_ground_model(spec);
  model.box.set_boundary_springs({0, 0, 0});
  std::ostringstream log;
  const auto res = standing_load_run(model, log);
  EXPECT_GT(res.substeps, 4) << log.str();
  EXPECT_GT(res.dt_s, 4 * plan_ground_steps(model, 0, false).dt_s) << "the road's elements no longer set the step";
  const std::size_t tail = std::size_t(0.9 * double(res.recorder.t_s().size()));
  for (std::size_t r = 0; r < 3; ++r) {
    const double p = peak(res.recorder.series(r, 5)), late = peak(res.recorder.series(r, 5), tail);
    std::printf("%s: late/peak |vz| %.4f with %d substeps\n", res.recorder.receivers()[r].name.c_str(), late / p, res.substeps);
    EXPECT_LT(late, 0.01 * p);
  }
}

TEST(SemGroundModel, PatchTestAcrossRoadAndLayers) {
  auto spec = small_spec();
  for (auto& l : spec.soil) l.material = soil1;
  for (auto& l : spec.road) l.material = soil1;
  const auto model = build_ground_model(spec);
  const auto& box = model.box;
  const auto& g = box.grid();
  const auto xs = node_coordinates(g.x_m, box.gll()), ys = node_coordinates(g.y_m, box.gll()),
             zs = node_coordinates(g.z_m, box.gll());
  const double A[3][3] = {{1e-3, 2e-4, -3e-4}, {5e-4, -7e-4, 1e-4}, {-2e-4, 3e-4, 4e-4}};
  std::vector<double> u(box.n_dofs(), 0.0), f(box.n_dofs(), 0.0);
  for (std::size_t iz = 0; iz < g.nzn(); ++iz)
    for (std::size_t iy = 0; iy < g.nyn(); ++iy)
      for (std::size_t ix = 0; ix < g.nxn(); ++ix)
        for (int i = 0; i < 3; ++i)
          u[3 * g.node(ix, iy, iz) + std::size_t(i)] = A[i][0] * xs[ix] + A[i][1] * ys[iy] + A[i][2] * zs[iz];
  box.subtract_internal_force(u.data(), nullptr, f.data());
  double scale = 0;
  for (double v : f) scale = std::max(scale, std::abs(v));
  // A node is inside the body when all 8 elements around it exist (not void, not outside the box).
  const std::size_t n = std::size_t(g.order);
  std::size_t checked = 0, interface_nodes = 0;
  for (std::size_t iz = 1; iz + 1 < g.nzn(); ++iz)
    for (std::size_t iy = 1; iy + 1 < g.nyn(); ++iy)
      for (std::size_t ix = 1; ix + 1 < g.nxn(); ++ix) {
        bool inside = true;
        for (int dz = -1; dz <= 0 && inside; ++dz)
          for (int dy = -1; dy <= 0 && inside; ++dy)
            for (int dx = -1; dx <= 0 && inside; ++dx) {
              const long exl = long(ix) / long(n) + ((ix % n == 0) ? dx : 0);
              const long eyl = long(iy) / long(n) + ((iy % n == 0) ? dy : 0);
              const long ezl = long(iz) / long(n) + ((iz % n == 0) ? dz : 0);
              if (exl < 0 || eyl < 0 || ezl < 0 || exl >= long(g.nex()) || eyl >= long(g.ney()) || ezl >= long(g.nez()) ||
                  box.is_void(g.element(std::size_t(exl), std::size_t(eyl), std::size_t(ezl))))
                inside = false;
            }
        if (!inside) continue;
        ++checked;
        if (std::abs(zs[iz]) < 1e-12) ++interface_nodes;
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(f[3 * g.node(ix, iy, iz) + std::size_t(i)], 0.0, 1e-10 * scale);
      }
  EXPECT_GT(interface_nodes, 0u);  // road-soil interface nodes were checked
  EXPECT_GT(checked, 1000u);
}

TEST(SemGroundModel, NoRoadModelReproducesLambLayered) {
  PointLoadBoxCase lc;
  lc.layers = {{1.5, soil1}, {0, soil2}};
  lc.receiver_distances_m = {3, 5};
  lc.size_m = 1.0, lc.extent_m = 7, lc.quarter = false, lc.duration_s = 0.12, lc.f0_hz = 30, lc.progress = false;
  lc.absorbing_layer_m = 0;  // the ground model below has the dashpots alone
  std::ostringstream log;
  const auto lamb = run_point_load_box(lc, log);
  GroundModelSpec s;
  s.soil = lc.layers;
  s.x_min_m = -7, s.x_max_m = 7, s.y_min_m = -7, s.y_max_m = 7, s.depth_m = 7, s.size_m = 1.0;
  const auto model = build_ground_model(s);
  ASSERT_EQ(model.box.grid().z_m.size(), partition(-7, 0, 1.0, {-1.5}).size());
  GroundRunCase c;
  c.duration_s = 0.12, c.ramp_s = 0, c.progress = false, c.dt_s = lamb.dt_s;
  c.receivers = {{"r3m", {0, 3, 0}}, {"r5m", {0, 5, 0}}};
  const std::size_t load = ElasticBox::dof(model.box.grid().node(model.box.grid().nxn() / 2, model.box.grid().nyn() / 2,
                                                                 model.box.grid().nzn() - 1), 2);
  const auto r = run_ground_loaded(
      model, [&](double t, auto& out) { out.emplace_back(load, -ground::ricker(t, 30, lamb.input.t0_s, 1000)); }, c, log);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto &a = lamb.recorder.series(k, 5), &b = r.recorder.series(k, 5);
    ASSERT_EQ(a.size(), b.size());
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    EXPECT_LE(d, 1e-9 * peak(a)) << k;
  }
}

TEST(SemGroundModel, ALatticeAlongXGivesEqualElementsThroughItsOrigin) {
  // Two boxes of other x ranges on the lattice through x = 0.7 m: the same elements, shifted by whole ones,
  // between their absorbing layers (graded beyond them); without the lattice the range is split evenly.
  auto edges = [](double x0, double x1, double origin) {
    GroundModelSpec s = small_spec(false);
    s.x_min_m = x0, s.x_max_m = x1, s.absorbing_layer_m = 2, s.x_lattice_origin_m = origin;
    return build_ground_model(s).box.grid().x_m;
  };
  const auto a = edges(-6, 6, 0.7), b = edges(-9.3, 4.1, 0.7);
  auto inner = [](const std::vector<double>& x) {  // the edges between the 2 m layers
    std::vector<double> out;
    for (double v : x)
      if (v >= x.front() + 2 - 1e-9 && v <= x.back() - 2 + 1e-9) out.push_back(v);
    return out;
  };
  const auto ia = inner(a), ib = inner(b);
  const double h = ia[1] - ia[0];
  for (const auto* x : {&ia, &ib})
    for (std::size_t i = 0; i < x->size(); ++i) {
      const double k = ((*x)[i] - 0.7) / h;
      EXPECT_NEAR(k, std::round(k), 1e-9) << "edge " << (*x)[i] << " off the lattice";
    }
  EXPECT_LE(a.front(), -6.0);  // the range grows outward to whole elements
  EXPECT_GE(a.back(), 6.0);
  EXPECT_GT(a.front(), -6.0 - h);
  EXPECT_LT(a.back(), 6.0 + h);
  const auto plain = edges(-6, 6, std::numeric_limits<double>::quiet_NaN());
  EXPECT_DOUBLE_EQ(plain.front(), -6.0);
  EXPECT_DOUBLE_EQ(plain.back(), 6.0);
  GroundModelSpec s = small_spec(false);
  s.x_lattice_origin_m = 7.5;
  EXPECT_THROW(build_ground_model(s), roadvib::InputError);
}
