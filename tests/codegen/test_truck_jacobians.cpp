// The truck models: symbolic Jacobians and point derivatives against central finite differences of
// the generated residual() and point(), and the static balance of the default suspension free lengths
// (moment balance of the validation truck's representative data: static axle loads about 46.6 kN and 72.1 kN).
#include <gtest/gtest.h>

#include <memory>

#include "roadvib/models/truck_2d.hpp"
#include "roadvib/models/truck_3axle_2d.hpp"
#include "test_helpers.hpp"

namespace {

using roadvib::vehicle::MultibodyModel;
using roadvib::vehicle::PointKinematics;

// Central difference step and tolerance: truncation ~h^2, rounding ~eps/h, both far below 1e-7.
constexpr double kStep = 1e-5, kTol = 1e-7;

struct State {
  std::vector<double> q, qd, qdd;
  double t;
};

State random_state(const MultibodyModel& m, std::mt19937& rng) {
  const int n = m.n_all();
  State s{roadvib::test::uniform(rng, n, -0.3, 0.3), roadvib::test::uniform(rng, n, -2, 2),
          roadvib::test::uniform(rng, n, -10, 10), 1.3};
  return s;
}

double norm_inf(const std::vector<double>& v) {
  double r = 0;
  for (double x : v) r = std::max(r, std::abs(x));
  return r;
}

// Finite-difference column j of f (a vector function) with respect to x[j].
template <class F>
std::vector<double> fd_column(std::vector<double>& x, int j, F f) {
  const double x0 = x[j], h = kStep * (1 + std::abs(x0));
  x[j] = x0 + h;
  auto fp = f();
  x[j] = x0 - h;
  auto fm = f();
  x[j] = x0;
  for (std::size_t i = 0; i < fp.size(); ++i) fp[i] = (fp[i] - fm[i]) / (2 * h);
  return fp;
}

void check_model(MultibodyModel& m) {
  SCOPED_TRACE(std::string(m.name()));
  std::mt19937 rng(2024);
  const int nf = m.n_free(), na = m.n_all();
  for (int trial = 0; trial < 5; ++trial) {
    State s = random_state(m, rng);
    auto residual = [&] {
      std::vector<double> r(na);
      m.residual(s.t, s.q.data(), s.qd.data(), s.qdd.data(), r.data());
      r.resize(nf);
      return r;
    };
    std::vector<double> K(nf * nf), C(nf * nf), M(nf * nf);
    m.jacobians(s.t, s.q.data(), s.qd.data(), s.qdd.data(), K.data(), C.data(), M.data());
    const double scale = norm_inf(M) + norm_inf(K) + norm_inf(C);
    ASSERT_GT(scale, 0.0);
    for (int j = 0; j < nf; ++j) {
      const auto dq = fd_column(s.q, j, residual), dqd = fd_column(s.qd, j, residual),
                 dqdd = fd_column(s.qdd, j, residual);
      for (int i = 0; i < nf; ++i) {
        EXPECT_NEAR(K[i + nf * j], dq[i], kTol * scale) << "dr_dq " << i << "," << j;
        EXPECT_NEAR(C[i + nf * j], dqd[i], kTol * scale) << "dr_dqd " << i << "," << j;
        EXPECT_NEAR(M[i + nf * j], dqdd[i], kTol * scale) << "dr_dqdd " << i << "," << j;
      }
    }
    // Point kinematics of every point.
    for (int k = 0; k < static_cast<int>(m.points().size()); ++k) {
      SCOPED_TRACE(std::string(m.points()[k].name));
      std::vector<double> jac(3 * na), dvel(3 * nf), st(na * nf);
      PointKinematics out;
      out.jac = jac.data();
      out.dvel_dq = dvel.data();
      m.point(k, s.t, s.q.data(), s.qd.data(), out);
      auto pos = [&] {
        PointKinematics o;
        m.point(k, s.t, s.q.data(), s.qd.data(), o);
        return std::vector<double>{o.pos[0], o.pos[1], o.pos[2]};
      };
      auto vel = [&] {
        PointKinematics o;
        m.point(k, s.t, s.q.data(), s.qd.data(), o);
        return std::vector<double>{o.vel[0], o.vel[1], o.vel[2]};
      };
      const double F[3] = {3e3, -1e3, 5e4};
      auto gen_force = [&] {  // jac^T F over all coordinates
        std::vector<double> j2(3 * na), g(na);
        PointKinematics o;
        o.jac = j2.data();
        m.point(k, s.t, s.q.data(), s.qd.data(), o);
        for (int i = 0; i < na; ++i) g[i] = j2[3 * i] * F[0] + j2[3 * i + 1] * F[1] + j2[3 * i + 2] * F[2];
        return g;
      };
      m.point_force_stiffness(k, s.t, s.q.data(), F, st.data());
      const double js = 1 + norm_inf(jac), vs = 1 + norm_inf(dvel), ss = 1 + norm_inf(st);
      for (int j = 0; j < na; ++j) {
        const auto dp = fd_column(s.q, j, pos), dv = fd_column(s.qd, j, vel);
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(jac[i + 3 * j], dp[i], kTol * js) << "jac = d pos/d q " << i << "," << j;
          EXPECT_NEAR(jac[i + 3 * j], dv[i], kTol * js) << "jac = d vel/d qd " << i << "," << j;
        }
      }
      for (int j = 0; j < nf; ++j) {
        const auto dv = fd_column(s.q, j, vel), dg = fd_column(s.q, j, gen_force);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(dvel[i + 3 * j], dv[i], kTol * vs) << "dvel_dq " << i << "," << j;
        for (int i = 0; i < na; ++i) EXPECT_NEAR(st[i + na * j], dg[i], kTol * std::max(ss, 5e4 * js)) << "stiffness " << i << "," << j;
      }
    }
  }
}

TEST(TruckJacobians, Truck2dAgainstFiniteDifferences) {
  roadvib::models::truck_2d m;
  check_model(m);
}

TEST(TruckJacobians, Truck3AxleAgainstFiniteDifferences) {
  roadvib::models::truck_3axle_2d m;
  check_model(m);
}

// At z = theta = 0 (suspension lengths = cg_height_m) the default free lengths make the springs carry
// loads that hold the body in equilibrium: r_body(q = 0, q'' = 0) = sum over springs of jac^T F.
// Returns the axle loads (tyre forces needed for the axle rows).
std::vector<double> static_axle_loads(MultibodyModel& m) {
  const int na = m.n_all();
  std::vector<double> q(na, 0.0), zero(na, 0.0), r(na), Q(na, 0.0);
  m.residual(0.0, q.data(), zero.data(), zero.data(), r.data());
  auto p = m.parameters();
  for (const auto& fe : m.force_elements()) {
    if (fe.type != "spring_damper") continue;
    std::vector<double> ja(3 * na), jb(3 * na);
    PointKinematics a, b;
    a.jac = ja.data();
    b.jac = jb.data();
    m.point(fe.point_a, 0.0, q.data(), zero.data(), a);
    m.point(fe.point_b, 0.0, q.data(), zero.data(), b);
    double d[3], l = 0;
    for (int i = 0; i < 3; ++i) {
      d[i] = a.pos[i] - b.pos[i];
      l += d[i] * d[i];
    }
    l = std::sqrt(l);
    EXPECT_NEAR(l, p[m.parameter_index("cg_height_m")], 1e-12);
    const double f = p[fe.stiffness_param] * (p[fe.length_param] - l);  // compression positive
    for (int j = 0; j < na; ++j)
      for (int i = 0; i < 3; ++i) Q[j] += f * d[i] / l * (ja[i + 3 * j] - jb[i + 3 * j]);
  }
  const int zb = m.coordinate_index("z_body_m"), th = m.coordinate_index("theta_body_rad");
  EXPECT_NEAR(Q[zb], r[zb], 1e-9 * r[zb]) << "vertical balance of the body";
  EXPECT_NEAR(Q[th], 0.0, 1e-9 * r[zb]) << "moment balance of the body";
  EXPECT_NEAR(r[th], 0.0, 1e-9 * r[zb]);
  std::vector<double> loads;
  for (int i = 1;; ++i) {
    const int z = m.coordinate_index("z_axle" + std::to_string(i) + "_m");
    if (z < 0) break;
    loads.push_back(r[z] - Q[z]);  // tyre force the axle row needs: m_i g + spring load
  }
  return loads;
}

TEST(TruckStatics, Truck2dDefaultsBalance) {
  roadvib::models::truck_2d m;
  const auto loads = static_axle_loads(m);
  ASSERT_EQ(loads.size(), 2u);
  // The validation truck's static axle loads: about 46.6 kN (front) and 72.1 kN (rear).
  EXPECT_NEAR(loads[0], 46.6e3, 0.05e3);
  EXPECT_NEAR(loads[1], 72.1e3, 0.05e3);
  EXPECT_NEAR(loads[0] + loads[1], 12100 * 9.81, 1e-6);
}

TEST(TruckStatics, Truck3AxleDefaultsBalance) {
  roadvib::models::truck_3axle_2d m;
  const auto loads = static_axle_loads(m);
  ASSERT_EQ(loads.size(), 3u);
  double total_mass = 0;
  for (const char* n : {"m_body_kg", "m_axle1_kg", "m_axle2_kg", "m_axle3_kg"}) total_mass += m.parameters()[m.parameter_index(n)];
  EXPECT_NEAR(loads[0] + loads[1] + loads[2], total_mass * 9.81, 1e-6);
  for (double f : loads) EXPECT_GT(f, 0.0);
}

TEST(TruckLayout, Truck2dNamesAndOrder) {
  roadvib::models::truck_2d m;
  const char* coords[] = {"z_body_m", "theta_body_rad", "z_axle1_m", "z_axle2_m", "x_m", "phi_wheel1_rad", "phi_wheel2_rad"};
  ASSERT_EQ(m.n_all(), 7);
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(m.coordinates()[j].name, coords[j]);
    EXPECT_EQ(m.coordinates()[j].imposed, j >= 4);
  }
  const char* fes[] = {"suspension1", "suspension2", "tyre1", "tyre2"};
  ASSERT_EQ(m.force_elements().size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m.force_elements()[i].name, fes[i]);
  EXPECT_EQ(m.force_elements()[2].point_a, m.point_index("axle1_centre"));
  EXPECT_EQ(m.force_elements()[3].point_a, m.point_index("axle2_centre"));
  for (const char* n : {"speed_m_s", "x0_m", "wheelbase_m", "cg_behind_front_m", "cg_height_m", "m_body_kg",
                        "I_pitch_kg_m2", "m_axle1_kg", "m_axle2_kg", "I_wheel1_kg_m2", "I_wheel2_kg_m2", "k_susp1_N_m",
                        "k_susp2_N_m", "c_susp1_N_s_m", "c_susp2_N_s_m", "k_tyre1_N_m", "k_tyre2_N_m", "c_tyre1_N_s_m",
                        "c_tyre2_N_s_m", "R0_m", "l_susp1_m", "l_susp2_m"})
    EXPECT_GE(m.parameter_index(n), 0) << n;
  // x = x0 + v t and wheel spin (x - x0) / R0.
  double qi[3], qdi[3], qddi[3];
  m.imposed(2.0, qi, qdi, qddi);
  const double v = 30.0 / 3.6;
  EXPECT_NEAR(qi[0], -15.0 + 2 * v, 1e-12);
  EXPECT_NEAR(qi[1], 2 * v / 0.5, 1e-12);
  EXPECT_NEAR(qdi[2], v / 0.5, 1e-12);
  EXPECT_EQ(qddi[0], 0.0);
}

}  // namespace
