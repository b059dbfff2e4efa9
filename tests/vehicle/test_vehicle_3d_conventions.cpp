// Geometry and sign conventions of the shipped 3D models at the design configuration (free coordinates
// 0, imposed ones at t = 0), from the generated point kinematics: the tyres sit where the hand models put
// them (hand_models_3d.hpp), numbered front to rear and within an axle left (+y) then right (-y); a
// positive body pitch lowers the points ahead of the centre of gravity (dz = -X dtheta, nose down) and a
// positive body roll raises the points on the left (dz = Y dphi).
#include <gtest/gtest.h>

#include <vector>

#include "hand_models_3d.hpp"

using namespace roadvib;

namespace {

std::vector<double> position(const vehicle::MultibodyModel& m, int point, const std::vector<double>& qf) {
  const int na = m.n_all(), nf = m.n_free();
  std::vector<double> q(na, 0.0), qd(na, 0.0), qdd(na, 0.0), jac(3 * na), dv(3 * nf);
  for (int j = 0; j < nf; ++j) q[j] = qf[j];
  m.imposed(0.0, q.data() + nf, qd.data() + nf, qdd.data() + nf);
  vehicle::PointKinematics k;
  k.jac = jac.data();
  k.dvel_dq = dv.data();
  m.point(point, 0.0, q.data(), qd.data(), k);
  return {k.pos[0], k.pos[1], k.pos[2]};
}

}  // namespace

class Conventions3d : public ::testing::TestWithParam<std::string> {};

TEST_P(Conventions3d, TyrePositionsAndRotationSigns) {
  const std::string name = GetParam();
  auto m = models::make_model(name);
  auto hand = test::hand3d::make_hand(name, *m);
  const auto xy = hand->wheel_xy_m();
  const double x0 = test::param(*m, "x0_m"), a = test::param(*m, "cg_behind_front_m");
  const int nf = m->n_free();
  const std::vector<double> zero(nf, 0.0);
  std::size_t k = 0;
  for (const auto& fe : m->force_elements()) {
    if (fe.type != "tyre") continue;
    ASSERT_LT(k, xy.size());
    const auto p = position(*m, fe.point_a, zero);
    EXPECT_NEAR(p[0] - x0, xy[k].first, 1e-12) << fe.name;
    EXPECT_NEAR(p[1], xy[k].second, 1e-12) << fe.name;
    EXPECT_NEAR(p[2], test::param(*m, "R0_m"), 1e-12) << fe.name;
    ++k;
  }
  ASSERT_EQ(k, xy.size());
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {  // axle pairs: left then right, front to rear
    EXPECT_GT(xy[i].second, 0.0);
    EXPECT_DOUBLE_EQ(xy[i + 1].second, -xy[i].second);
    EXPECT_DOUBLE_EQ(xy[i + 1].first, xy[i].first);
    if (i >= 2) {
      EXPECT_LT(xy[i].first, xy[i - 2].first);
    }
  }
  // Every suspension's upper point rides on the body (or on a bogie beam pivoting on it).
  const int ith = m->coordinate_index("theta_body_rad"), iph = m->coordinate_index("phi_body_rad");
  ASSERT_GE(ith, 0);
  ASSERT_GE(iph, 0);
  const double d = 1e-6;
  int springs = 0;
  for (const auto& fe : m->force_elements()) {
    if (fe.type != "spring_damper") continue;
    const auto p0 = position(*m, fe.point_a, zero);
    std::vector<double> q = zero;
    q[ith] = d;
    const auto pt = position(*m, fe.point_a, q);
    q[ith] = 0;
    q[iph] = d;
    const auto pr = position(*m, fe.point_a, q);
    const double X = p0[0] - (x0 - a), Y = p0[1];  // relative to the body's centre of gravity
    EXPECT_NEAR((pt[2] - p0[2]) / d, -X, 1e-5) << fe.name << ": positive pitch lowers the nose";
    EXPECT_NEAR((pr[2] - p0[2]) / d, Y, 1e-5) << fe.name << ": positive roll raises the left side";
    ++springs;
  }
  EXPECT_GE(springs, 4);
}

INSTANTIATE_TEST_SUITE_P(Models, Conventions3d, ::testing::ValuesIn(test::hand3d::models_3d()),
                         [](const auto& tp) { return tp.param; });
