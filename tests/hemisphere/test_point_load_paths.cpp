// The point-load mode's other paths: the explicit scheme (central difference, diagonal mass, step
// from the mesh) and a layered input whose layers all have the same properties. Small tet4 hemisphere
// (R = 8 m, 0.7 m), Ricker f0 = 12 Hz, receivers at 2.5 and 5 m; each run is compared with the closed form
// (Kausel 2013 through tests/reference, independent of the FEM) over the P-to-Rayleigh window.
//  - Explicit: as accurate as the implicit Newmark run on the same mesh (that path is verified against the
//    closed form in test_lamb_scaled): error within max(1.25 e_implicit, e_implicit + 3 %); the Courant table
//    is printed; a step above the stable limit is an InputError naming --dt-s; an unknown scheme names --scheme.
//  - Explicit tet10 (order 2, R = 6.5 m, 1.75 m, f0 = 30 Hz: ~2.9 elements per lambda_S at f0, receivers at
//    2 and 4 m): by default the consistent mass (conjugate-gradient solve per step), within the same bound of
//    the implicit run. The HRZ diagonal (explicit_mass = "lumped") fails it, measured (lamb --explicit-mass):
//    vz 189 % / 129 % against the implicit run's 46 % / 42 %; the consistent mass gives 46 % / 43 %.
//  - Layered = homogeneous: the mesher puts the layer interfaces (z = -1.5 and -3 m) into the mesh, so the two
//    meshes differ and the histories cannot agree to round-off; they must agree within the discretisation
//    error: their difference below the larger of the two errors against the closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "roadvib/common/error.hpp"
#include "roadvib/hemisphere/point_load.hpp"
#include "roadvib/reference/lamb.hpp"

using namespace roadvib;
using namespace roadvib::hemisphere;

namespace {

const fem::Material& soil() {
  static const auto m = fem::Material::from_speeds("halfspace", 150, 300, 1900, 0, "halfspace");
  return m;
}

PointLoadCase small_case() {
  PointLoadCase c;
  c.layers = {{0, soil()}};
  c.f0_hz = 12;
  c.receiver_distances_m = {2.5, 5};
  c.radius_m = 8;
  c.size_m = 0.7;
  c.order = 1;
  c.duration_s = 0.25;
  c.progress = false;
  return c;
}

struct Done {
  PointLoadResult res;
  std::string log;
};

Done run(const PointLoadCase& c) {
  std::ostringstream log;
  Done d{run_point_load(c, log), log.str()};
  std::printf("%s", d.log.c_str());
  return d;
}

const Done& homogeneous_implicit() {
  static const Done d = run(small_case());
  return d;
}

/// Window [P arrival - 1.5/f0, Rayleigh arrival + 1.5/f0] at distance d (as in test_lamb_scaled).
std::pair<double, double> window(const PointLoadResult& res, double d) {
  const reference::HalfSpace hs{soil().cs_m_s(), soil().cp_m_s(), soil().rho_kg_m3};
  const double cr = hs.cs_m_s * reference::rayleigh_speed_ratio(reference::poisson_ratio(hs));
  const auto& c = res.input;
  return {std::max(0.0, c.t0_s + d / hs.cp_m_s - 1.5 / c.f0_hz),
          std::min(res.recorder.t_s().back(), c.t0_s + d / cr + 1.5 / c.f0_hz)};
}

/// Relative L2 error of v_z at receiver r against the closed form.
double lamb_error(const PointLoadResult& res, std::size_t r) {
  const reference::HalfSpace hs{soil().cs_m_s(), soil().cp_m_s(), soil().rho_kg_m3};
  const double d = res.input.receiver_distances_m[r];
  const auto& t = res.recorder.t_s();
  const auto ref = reference::lamb_ricker_velocity(hs, d, res.input.f0_hz, res.input.t0_s, res.input.force_N, t);
  std::vector<double> rz;
  for (const auto& v : ref) rz.push_back(v[0]);
  const auto [a, b] = window(res, d);
  return reference::relative_l2_error(t, res.recorder.series(r, 5), rz, a, b);
}

/// Relative L2 difference of v_z at receiver r between two runs (b interpolated linearly onto a's times).
double difference(const PointLoadResult& a, const PointLoadResult& b, std::size_t r) {
  const auto& ta = a.recorder.t_s();
  const auto& tb = b.recorder.t_s();
  std::vector<double> vb;
  for (double t : ta) {
    const auto it = std::lower_bound(tb.begin(), tb.end(), t);
    const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - tb.begin()), 1, tb.size() - 1);
    const double s = (t - tb[k - 1]) / (tb[k] - tb[k - 1]);
    vb.push_back((1 - s) * b.recorder.series(r, 5)[k - 1] + s * b.recorder.series(r, 5)[k]);
  }
  const auto [lo, hi] = window(a, a.input.receiver_distances_m[r]);
  return reference::relative_l2_error(ta, vb, a.recorder.series(r, 5), lo, hi);
}

/// The explicit run's vz error against the closed form at both receivers is no worse than the implicit
/// run's by more than 25 % (or 3 points), the figures printed.
void expect_explicit_as_accurate(const Done& e, const Done& i, const char* label) {
  for (std::size_t r = 0; r < 2; ++r) {
    const double ee = lamb_error(e.res, r), ei = lamb_error(i.res, r);
    std::printf("receiver %s: %svz error explicit %.2f %%, implicit %.2f %%, explicit-implicit %.2f %%\n",
                e.res.recorder.receivers()[r].name.c_str(), label, 100 * ee, 100 * ei, 100 * difference(i.res, e.res, r));
    EXPECT_LT(ee, std::max(1.25 * ei, ei + 0.03));
  }
}

}  // namespace

TEST(GroundPointLoadExplicit, AsAccurateAsTheImplicitRunOnTheSameMesh) {
  PointLoadCase c = small_case();
  c.scheme = "explicit";
  const Done e = run(c);
  const Done& i = homogeneous_implicit();
  EXPECT_EQ(e.res.scheme, "explicit");
  EXPECT_GT(e.res.dt_s, 0);
  EXPECT_LE(e.res.dt_s, e.res.dt_stable_s);
  EXPECT_NE(e.log.find("Courant"), std::string::npos);
  EXPECT_GT(e.res.resolution.regions.at(0).courant, 0);
  EXPECT_EQ(i.res.resolution.regions.at(0).courant, 0);
  expect_explicit_as_accurate(e, i, "");
}

TEST(GroundPointLoadExplicit, Tet10AsAccurateAsTheImplicitRunOnTheSameMesh) {
  PointLoadCase c = small_case();
  c.order = 2;
  c.radius_m = 6.5;
  c.size_m = 1.75;
  c.f0_hz = 30;
  c.receiver_distances_m = {2, 4};
  c.duration_s = 0.13;  // the end of the 4 m window, t0 + 4 / c_R + 1.5 / f0
  const Done i = run(c);
  c.scheme = "explicit";
  const Done e = run(c);
  EXPECT_EQ(e.res.input.explicit_mass, "consistent");  // "auto" for order 2
  EXPECT_TRUE(e.res.consistent_mass);
  EXPECT_LE(e.res.dt_s, e.res.dt_stable_s);
  expect_explicit_as_accurate(e, i, "tet10 ");
}

TEST(GroundPointLoadExplicit, StepAboveTheStableLimitNamesDtS) {
  PointLoadCase c = small_case();
  c.scheme = "explicit";
  c.dt_s = 5e-3;  // about ten times the stable step of this mesh
  c.duration_s = 0.01;
  std::ostringstream log;
  try {
    run_point_load(c, log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "--dt-s");
  }
  c.scheme = "leapfrog";
  try {
    (void)resolved(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.item(), "--scheme");
  }
}

TEST(GroundPointLoadLayers, IdenticalLayersReproduceTheHomogeneousRun) {
  PointLoadCase c = small_case();
  c.layers = {{1.5, soil()}, {1.5, soil()}, {0, soil()}};
  const Done l = run(c);
  const Done& h = homogeneous_implicit();
  ASSERT_EQ(l.res.resolution.regions.size(), 3u);  // layer_1, layer_2, halfspace: the layers are in the mesh
  EXPECT_NE(l.res.n_nodes, h.res.n_nodes);
  for (std::size_t r = 0; r < 2; ++r) {
    const double el = lamb_error(l.res, r), eh = lamb_error(h.res, r), d = difference(h.res, l.res, r);
    std::printf("receiver %s: vz error layered %.2f %%, homogeneous %.2f %%, layered-homogeneous %.2f %%\n",
                l.res.recorder.receivers()[r].name.c_str(), 100 * el, 100 * eh, 100 * d);
    EXPECT_LT(d, std::max(el, eh));
  }
}
