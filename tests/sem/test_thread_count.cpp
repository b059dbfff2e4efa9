// The spectral-element box stepped with 1, 2 and 3 OpenMP threads gives the same stable step and the same
// displacements and velocities bit for bit. The element loops split each colour between the threads by their
// share of the non-void elements, but every node still receives its elements' forces in the colour order, so
// the sums are formed alike whatever the thread count. The model is large enough for every threaded loop to
// run in parallel (more than 100 000 DOF, 256 elements, 16 layer elements): two damped soils, a stiff
// undamped road strip with void air beside it under local time stepping, boundary springs, the perfectly
// matched layer, band-limited damping and a vertical Ricker force on the road.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "roadvib/ground/ricker.hpp"
#include "roadvib/sem/elastic_box.hpp"
#include "roadvib/sem/explicit_stepper.hpp"

using namespace roadvib;
using namespace roadvib::sem;

namespace {

const auto soft = fem::Material::from_speeds("soft", 150, 300, 1900, 2e-4, "soft");
const auto stiff = fem::Material::from_speeds("stiff", 250, 500, 1900, 2e-4, "stiff");
const auto asphalt = fem::Material::from_speeds("asphalt", 900, 1700, 2300, 0, "asphalt");

struct SteppedBox {
  double dt = 0;
  int substeps = 0;
  std::vector<double> u, v;
};

/// 10 x 8 x 6 m in 1 m elements of order 4 with a 0.3 m asphalt strip on top for |y| < 1.5 m (void air beside
/// it), 40 steps of a 2 m perfectly matched layer on the absorbing faces, with `threads` OpenMP threads.
SteppedBox run_with_threads(int threads) {
  omp_set_num_threads(threads);
  BoxGrid g;
  g.order = 4;
  g.x_m = partition(-5, 5, 1), g.y_m = partition(-4, 4, 1, {-1.5, 1.5}), g.z_m = partition(-6, 0, 1);
  g.z_m.push_back(0.3);
  std::vector<std::uint16_t> region(g.n_elements());
  std::vector<std::uint8_t> road(g.n_elements(), 0);
  for (std::size_t ez = 0; ez < g.nez(); ++ez)
    for (std::size_t ey = 0; ey < g.ney(); ++ey)
      for (std::size_t ex = 0; ex < g.nex(); ++ex) {
        const std::size_t e = g.element(ex, ey, ez);
        const bool on_road = std::abs(0.5 * (g.y_m[ey] + g.y_m[ey + 1])) < 1.5;
        if (g.z_m[ez] >= 0)
          region[e] = on_road ? 2 : ElasticBox::kVoid, road[e] = on_road;
        else
          region[e] = g.z_m[ez] >= -3 ? 0 : 1;
      }
  ElasticBox box(g, {soft, stiff, asphalt}, region);
  box.set_boundary_springs({0.5, 0.2, 0});
  AbsorbingLayer layer;
  layer.thickness_m = 2, layer.round_trip_amplitude = 1e-3, layer.kind = AbsorbingLayer::Kind::pml;
  layer.pml_alpha_per_s = 60, layer.pml_speed_m_s = 500;
  box.add_absorbing_layer(layer);
  const double tau = 2e-5;
  const auto plan = plan_local_time_stepping(box, road, 0.9, 0, 0, tau);
  ExplicitStepper st(box, plan.dt_s, LocalTimeStepping{road, plan.substeps, plan.coarse_stable_dt_s}, tau);
  const auto gll = make_gll(g.order);
  const auto xs = node_coordinates(g.x_m, gll), ys = node_coordinates(g.y_m, gll);
  std::size_t ix = 0, iy = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) ix = std::abs(xs[i] - 0.6) < std::abs(xs[ix] - 0.6) ? i : ix;
  for (std::size_t i = 0; i < ys.size(); ++i) iy = std::abs(ys[i] - 0.3) < std::abs(ys[iy] - 0.3) ? i : iy;
  const std::size_t dof = ElasticBox::dof(g.node(ix, iy, g.nzn() - 1), 2);
  for (int s = 0; s < 40; ++s) st.step({{dof, ground::ricker(st.t(), 40, 0.005, -1e4)}});
  omp_set_num_threads(1);
  return {plan.dt_s, plan.substeps, st.u(), st.v_half()};
}

std::size_t differing(const std::vector<double>& a, const std::vector<double>& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(SemThreads, OneTwoAndThreeThreadsStepTheBoxBitForBitAlike) {
  const SteppedBox one = run_with_threads(1);
  double peak = 0;
  for (double x : one.u) peak = std::max(peak, std::abs(x));
  ASSERT_GT(one.u.size(), 100000u);
  ASSERT_GT(one.substeps, 1);
  ASSERT_GT(peak, 0.0) << "the force moved nothing: the comparison below would be empty";
  ASSERT_TRUE(std::isfinite(peak));
  for (int threads : {2, 3}) {
    const SteppedBox r = run_with_threads(threads);
    EXPECT_EQ(r.dt, one.dt) << threads << " threads";
    EXPECT_EQ(r.substeps, one.substeps) << threads << " threads";
    EXPECT_EQ(differing(r.u, one.u), 0u) << threads << " threads: displacements differ";
    EXPECT_EQ(differing(r.v, one.v), 0u) << threads << " threads: velocities differ";
  }
}

}  // namespace
