// Hand-derived counterparts of the shipped 3D vehicle models (models/truck_3d.cpp, truck_3axle_3d.cpp,
// city_bus_3d.cpp, car_3d.cpp), written from their geometry independently of the generator:
//  - per-wheel static loads by moment balance (axle loads about the front axle, left = right by the
//    lateral symmetry, the tandem split by the balance beams' equal arms);
//  - the linear model M, K, C about the design position from rigid-body small-motion kinematics:
//    a body point at (X, Y, 0) in the body frame rises by z - X theta + Y phi (pitch theta about +y,
//    positive nose down; roll phi about +x, positive left side up); with every spring mount at the
//    centre-of-gravity height and every seat on the axle's y axis the springs stay vertical to first
//    order and the preloads add no first-order geometric stiffness;
//  - the exact mechanical energy in the frame moving with the vehicle (x imposed at constant speed, so
//    the constant forward kinetic energy and the constant wheel-spin energy are left out), with the
//    rotations as matrices: body R = Ry(theta) Rx(phi), body angular velocity in the body frame
//    omega = Rx(phi)^T (0, theta', 0) + (phi', 0, 0), point velocity R (omega x p).
// Parameters are read from the model (current values, overrides included).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vehicle_test_util.hpp"

namespace roadvib::test::hand3d {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

inline M3 Rx(double a) { return Eigen::AngleAxisd(a, V3::UnitX()).toRotationMatrix(); }
inline M3 Ry(double a) { return Eigen::AngleAxisd(a, V3::UnitY()).toRotationMatrix(); }

struct Linear {
  Mat M, K, C;
};

/// k a a^T: the stiffness (or damping, or mass) of an element whose deflection (or velocity) is a . q.
inline void add(Mat& A, double k, const Vec& a) { A += k * a * a.transpose(); }

/// A coefficient vector of size n from (index, coefficient) pairs.
inline Vec coeffs(int n, std::initializer_list<std::pair<int, double>> c) {
  Vec a = Vec::Zero(n);
  for (auto [i, v] : c) a[i] += v;
  return a;
}

inline double spring_energy(double k, double l0, const V3& a, const V3& b) {
  const double l = (a - b).norm();
  return 0.5 * k * (l - l0) * (l - l0);
}

/// Point-follower tyre on the flat road (height 0): deflection R0 - z_centre, pushes only.
inline double tyre_energy(double k, double R0, double z_centre) {
  const double d = std::max(0.0, R0 - z_centre);
  return 0.5 * k * d * d;
}

/// The sprung body: centre at (-a, 0, R0 + h + z) in the moving frame (origin under the front axle).
struct BodyPose {
  V3 p, v;       // centre of mass, its velocity relative to the moving frame
  M3 R;          // body to ground
  V3 w;          // angular velocity in the body frame
  BodyPose(double a, double R0, double h, double z, double th, double ph, double zd, double thd, double phd)
      : p(-a, 0, R0 + h + z), v(0, 0, zd), R(Ry(th) * Rx(ph)), w(Rx(ph).transpose() * V3(0, thd, 0) + V3(phd, 0, 0)) {}
  V3 point(const V3& local) const { return p + R * local; }
  V3 velocity(const V3& local) const { return v + R * w.cross(local); }
  double kinetic(double m, const V3& I) const { return 0.5 * m * v.squaredNorm() + 0.5 * w.dot(I.asDiagonal() * w); }
};

class HandModel {
 public:
  virtual ~HandModel() = default;
  /// The free coordinates, in the order the hand model uses (must equal the model's).
  virtual std::vector<std::string> coordinates() const = 0;
  /// Total mass of the vehicle, kg.
  virtual double total_mass_kg() const = 0;
  /// Design position (x relative to the front axle, y) of each tyre's wheel centre, m.
  virtual std::vector<std::pair<double, double>> wheel_xy_m() const = 0;
  /// Static vertical load of each tyre, declaration order (front to rear, left then right), N.
  virtual std::vector<double> static_wheel_loads_N() const = 0;
  /// M, K, C about the design position.
  virtual Linear linear() const = 0;
  /// Mechanical energy (kinetic relative to the moving frame + springs + tyres + gravity), J.
  virtual double energy(const Vec& q, const Vec& qd) const = 0;
};

// ---- two rigid axles, a left and a right spring per axle (truck_3d, city_bus_3d) ----
// q = (z_body, theta, phi, z_axle1, phi_axle1, z_axle2, phi_axle2).
class TwoAxleRigid : public HandModel {
 public:
  TwoAxleRigid(const vehicle::MultibodyModel& m, bool one_track) {
    auto P = [&](const char* n) { return test::param(m, n); };
    g = P("g_m_s2"), L = P("wheelbase_m"), a = P("cg_behind_front_m"), h = P("cg_height_m"), R0 = P("R0_m");
    mb = P("m_body_kg"), Ib = V3(P("I_roll_kg_m2"), P("I_pitch_kg_m2"), P("I_yaw_kg_m2"));
    ma[0] = P("m_axle1_kg"), ma[1] = P("m_axle2_kg"), Ira[0] = P("I_roll_axle1_kg_m2"), Ira[1] = P("I_roll_axle2_kg_m2");
    tr[0] = one_track ? P("track_width_m") : P("track_width1_m");
    tr[1] = one_track ? P("track_width_m") : P("track_width2_m");
    st[0] = P("spring_track1_m"), st[1] = P("spring_track2_m");
    ks[0] = P("k_susp1_per_side_N_m"), ks[1] = P("k_susp2_per_side_N_m");
    cs[0] = P("c_susp1_per_side_N_s_m"), cs[1] = P("c_susp2_per_side_N_s_m");
    kt[0] = P("k_tyre1_per_side_N_m"), kt[1] = P("k_tyre2_per_side_N_m");
    ct[0] = P("c_tyre1_per_side_N_s_m"), ct[1] = P("c_tyre2_per_side_N_s_m");
    l0[0] = P("l_susp1_m"), l0[1] = P("l_susp2_m");
  }
  std::vector<std::string> coordinates() const override {
    return {"z_body_m", "theta_body_rad", "phi_body_rad", "z_axle1_m", "phi_axle1_rad", "z_axle2_m", "phi_axle2_rad"};
  }
  double total_mass_kg() const override { return mb + ma[0] + ma[1]; }
  std::vector<std::pair<double, double>> wheel_xy_m() const override {
    return {{0, tr[0] / 2}, {0, -tr[0] / 2}, {-L, tr[1] / 2}, {-L, -tr[1] / 2}};
  }
  std::vector<double> static_wheel_loads_N() const override {
    // Moment balance of the body about the front axle: rear sprung load m g a / L.
    const double F1 = ma[0] * g + mb * g * (L - a) / L, F2 = ma[1] * g + mb * g * a / L;
    return {F1 / 2, F1 / 2, F2 / 2, F2 / 2};
  }
  Linear linear() const override {
    const int n = 7;
    Linear r{Mat::Zero(n, n), Mat::Zero(n, n), Mat::Zero(n, n)};
    r.M.diagonal() << mb, Ib[1], Ib[0], ma[0], Ira[0], ma[1], Ira[1];
    const double X[2] = {a, -(L - a)};  // spring mounts in the body frame
    for (int i = 0; i < 2; ++i) {
      const int zi = 3 + 2 * i, pi = 4 + 2 * i;
      for (double s : {1.0, -1.0}) {
        // Spring: mount rise z - X theta + Y phi minus seat rise z_i + Y phi_i.
        const Vec d = coeffs(n, {{0, 1}, {1, -X[i]}, {2, s * st[i] / 2}, {zi, -1}, {pi, -s * st[i] / 2}});
        add(r.K, ks[i], d);
        add(r.C, cs[i], d);
        // Tyre: wheel-centre rise z_i + y phi_i.
        const Vec w = coeffs(n, {{zi, 1}, {pi, s * tr[i] / 2}});
        add(r.K, kt[i], w);
        add(r.C, ct[i], w);
      }
    }
    return r;
  }
  double energy(const Vec& q, const Vec& qd) const override {
    const BodyPose b(a, R0, h, q[0], q[1], q[2], qd[0], qd[1], qd[2]);
    double E = b.kinetic(mb, Ib) + g * mb * b.p.z();
    const double X[2] = {a, -(L - a)}, xa[2] = {0.0, -L};
    for (int i = 0; i < 2; ++i) {
      const double z = q[3 + 2 * i], ph = q[4 + 2 * i], zd = qd[3 + 2 * i], phd = qd[4 + 2 * i];
      const V3 c(xa[i], 0, R0 + z);
      const M3 Ra = Rx(ph);
      // Axle: translation along z and roll; its spin energy (I_wheel, equal roll and yaw inertias) is constant.
      E += 0.5 * ma[i] * zd * zd + 0.5 * Ira[i] * phd * phd + g * ma[i] * c.z();
      for (double s : {1.0, -1.0}) {
        E += spring_energy(ks[i], l0[i], b.point(V3(X[i], s * st[i] / 2, 0)), c + Ra * V3(0, s * st[i] / 2, 0));
        E += tyre_energy(kt[i], R0, (c + Ra * V3(0, s * tr[i] / 2, 0)).z());
      }
    }
    return E;
  }

 private:
  double g, L, a, h, R0, mb, ma[2], Ira[2], tr[2], st[2], ks[2], cs[2], kt[2], ct[2], l0[2];
  V3 Ib;
};

// ---- three axles, tandem on left and right balance beams pivoting on the body (truck_3axle_3d) ----
// q = (z_body, theta, phi, z1, phi1, z2, phi2, z3, phi3, theta_bogie_left, theta_bogie_right).
class ThreeAxleBogie : public HandModel {
 public:
  explicit ThreeAxleBogie(const vehicle::MultibodyModel& m) {
    auto P = [&](const std::string& n) { return test::param(m, n.c_str()); };
    g = P("g_m_s2"), L = P("wheelbase_m"), s = P("tandem_spread_m"), a = P("cg_behind_front_m"), h = P("cg_height_m");
    R0 = P("R0_m"), mb = P("m_body_kg"), Ib = V3(P("I_roll_kg_m2"), P("I_pitch_kg_m2"), P("I_yaw_kg_m2"));
    mbeam = P("m_bogie_beam_kg"), Ibeam = V3(P("I_bogie_beam_roll_kg_m2"), P("I_bogie_beam_kg_m2"), P("I_bogie_beam_kg_m2"));
    tr[0] = P("track_width1_m"), tr[1] = tr[2] = P("track_width23_m");
    st[0] = P("spring_track1_m"), st[1] = st[2] = P("spring_track23_m");
    l0[0] = P("l_susp1_m"), l0[1] = l0[2] = P("l_susp23_m");
    for (int i = 0; i < 3; ++i) {
      const std::string n = std::to_string(i + 1);
      ma[i] = P("m_axle" + n + "_kg"), Ira[i] = P("I_roll_axle" + n + "_kg_m2");
      ks[i] = P("k_susp" + n + "_per_side_N_m"), cs[i] = P("c_susp" + n + "_per_side_N_s_m");
      kt[i] = P("k_tyre" + n + "_per_side_N_m"), ct[i] = P("c_tyre" + n + "_per_side_N_s_m");
    }
    xa[0] = 0, xa[1] = -L + s / 2, xa[2] = -L - s / 2;
  }
  std::vector<std::string> coordinates() const override {
    return {"z_body_m",  "theta_body_rad", "phi_body_rad",  "z_axle1_m",           "phi_axle1_rad",        "z_axle2_m",
            "phi_axle2_rad", "z_axle3_m",  "phi_axle3_rad", "theta_bogie_left_rad", "theta_bogie_right_rad"};
  }
  double total_mass_kg() const override { return mb + 2 * mbeam + ma[0] + ma[1] + ma[2]; }
  std::vector<std::pair<double, double>> wheel_xy_m() const override {
    std::vector<std::pair<double, double>> w;
    for (int i = 0; i < 3; ++i) w.insert(w.end(), {{xa[i], tr[i] / 2}, {xa[i], -tr[i] / 2}});
    return w;
  }
  std::vector<double> static_wheel_loads_N() const override {
    // Body about the front axle: the two trunnions (at L) carry m g a / L; each beam (equal arms, free in
    // pitch) splits its trunnion load plus its weight equally between its two end springs.
    const double F1 = ma[0] * g + mb * g * (L - a) / L;
    const double S = (mb * g * a / L / 2 + mbeam * g) / 2;  // one beam-end spring
    return {F1 / 2, F1 / 2, S + ma[1] * g / 2, S + ma[1] * g / 2, S + ma[2] * g / 2, S + ma[2] * g / 2};
  }
  Linear linear() const override {
    const int n = 11;
    Linear r{Mat::Zero(n, n), Mat::Zero(n, n), Mat::Zero(n, n)};
    r.M(0, 0) += mb, r.M(1, 1) += Ib[1], r.M(2, 2) += Ib[0];  // body: bounce, pitch, roll
    for (int i = 0; i < 3; ++i) {
      add(r.M, ma[i], coeffs(n, {{3 + 2 * i, 1}}));
      add(r.M, Ira[i], coeffs(n, {{4 + 2 * i, 1}}));
    }
    const double xp = a - L;  // trunnions in the body frame
    for (double sg : {1.0, -1.0}) {
      const int ib = sg > 0 ? 9 : 10;
      const double yp = sg * st[1] / 2;
      // Beam centre (at the trunnion) rises z - xp theta + yp phi; it pitches at theta' + theta_b' and rolls with the body.
      add(r.M, mbeam, coeffs(n, {{0, 1}, {1, -xp}, {2, yp}}));
      add(r.M, Ibeam[1], coeffs(n, {{1, 1}, {ib, 1}}));
      add(r.M, Ibeam[0], coeffs(n, {{2, 1}}));
      // Front spring of this side.
      const Vec d1 = coeffs(n, {{0, 1}, {1, -a}, {2, sg * st[0] / 2}, {3, -1}, {4, -sg * st[0] / 2}});
      add(r.K, ks[0], d1);
      add(r.C, cs[0], d1);
      // Beam ends (e = +1 front, over axle 2; e = -1 rear, over axle 3) at beam-frame (e s/2, 0, 0):
      // rise z - (xp + e s/2) theta + yp phi - e s/2 theta_b, minus the seat's z_i + yp phi_i.
      for (int e : {1, -1}) {
        const int i = e > 0 ? 1 : 2;
        const Vec d = coeffs(n, {{0, 1}, {1, -(xp + e * s / 2)}, {2, yp}, {ib, -e * s / 2}, {3 + 2 * i, -1}, {4 + 2 * i, -yp}});
        add(r.K, ks[i], d);
        add(r.C, cs[i], d);
      }
      for (int i = 0; i < 3; ++i) {
        const Vec w = coeffs(n, {{3 + 2 * i, 1}, {4 + 2 * i, sg * tr[i] / 2}});
        add(r.K, kt[i], w);
        add(r.C, ct[i], w);
      }
    }
    return r;
  }
  double energy(const Vec& q, const Vec& qd) const override {
    const BodyPose b(a, R0, h, q[0], q[1], q[2], qd[0], qd[1], qd[2]);
    double E = b.kinetic(mb, Ib) + g * mb * b.p.z();
    V3 c[3];
    M3 Ra[3];
    for (int i = 0; i < 3; ++i) {
      const double z = q[3 + 2 * i], zd = qd[3 + 2 * i], phd = qd[4 + 2 * i];
      c[i] = V3(xa[i], 0, R0 + z);
      Ra[i] = Rx(q[4 + 2 * i]);
      E += 0.5 * ma[i] * zd * zd + 0.5 * Ira[i] * phd * phd + g * ma[i] * c[i].z();
    }
    for (double sg : {1.0, -1.0}) {
      const int ib = sg > 0 ? 9 : 10;
      const V3 P(a - L, sg * st[1] / 2, 0);
      // Beam: centre at the trunnion, frame R Ry(theta_b), angular velocity Ry(theta_b)^T omega + (0, theta_b', 0).
      const M3 Rbeam = b.R * Ry(q[ib]);
      const V3 wb = Ry(q[ib]).transpose() * b.w + V3(0, qd[ib], 0), vb = b.velocity(P);
      E += 0.5 * mbeam * vb.squaredNorm() + 0.5 * wb.dot(Ibeam.asDiagonal() * wb) + g * mbeam * b.point(P).z();
      E += spring_energy(ks[0], l0[0], b.point(V3(a, sg * st[0] / 2, 0)), c[0] + Ra[0] * V3(0, sg * st[0] / 2, 0));
      for (int e : {1, -1}) {
        const int i = e > 0 ? 1 : 2;
        const V3 end = b.point(P) + Rbeam * V3(e * s / 2, 0, 0);
        E += spring_energy(ks[i], l0[i], end, c[i] + Ra[i] * V3(0, sg * st[i] / 2, 0));
      }
      for (int i = 0; i < 3; ++i) E += tyre_energy(kt[i], R0, (c[i] + Ra[i] * V3(0, sg * tr[i] / 2, 0)).z());
    }
    return E;
  }

 private:
  double g, L, s, a, h, R0, mb, mbeam, ma[3], Ira[3], tr[3], st[3], ks[3], cs[3], kt[3], ct[3], l0[3], xa[3];
  V3 Ib, Ibeam;
};

// ---- four independent wheels moving vertically (car_3d) ----
// q = (z_body, theta, phi, z_wheel1..4) with wheels front left, front right, rear left, rear right.
class FourWheelIndependent : public HandModel {
 public:
  explicit FourWheelIndependent(const vehicle::MultibodyModel& m) {
    auto P = [&](const char* n) { return test::param(m, n); };
    g = P("g_m_s2"), L = P("wheelbase_m"), a = P("cg_behind_front_m"), h = P("cg_height_m"), R0 = P("R0_m");
    mb = P("m_body_kg"), Ib = V3(P("I_roll_kg_m2"), P("I_pitch_kg_m2"), P("I_yaw_kg_m2"));
    mw[0] = P("m_wheel1_kg"), mw[1] = P("m_wheel2_kg"), tr[0] = P("track_width1_m"), tr[1] = P("track_width2_m");
    ks[0] = P("k_susp1_per_side_N_m"), ks[1] = P("k_susp2_per_side_N_m");
    cs[0] = P("c_susp1_per_side_N_s_m"), cs[1] = P("c_susp2_per_side_N_s_m");
    kt[0] = P("k_tyre1_per_side_N_m"), kt[1] = P("k_tyre2_per_side_N_m");
    ct[0] = P("c_tyre1_per_side_N_s_m"), ct[1] = P("c_tyre2_per_side_N_s_m");
    l0[0] = P("l_susp1_m"), l0[1] = P("l_susp2_m");
  }
  std::vector<std::string> coordinates() const override {
    return {"z_body_m", "theta_body_rad", "phi_body_rad", "z_wheel1_m", "z_wheel2_m", "z_wheel3_m", "z_wheel4_m"};
  }
  double total_mass_kg() const override { return mb + 2 * mw[0] + 2 * mw[1]; }
  std::vector<std::pair<double, double>> wheel_xy_m() const override {
    return {{0, tr[0] / 2}, {0, -tr[0] / 2}, {-L, tr[1] / 2}, {-L, -tr[1] / 2}};
  }
  std::vector<double> static_wheel_loads_N() const override {
    const double F1 = mw[0] * g + mb * g * (L - a) / L / 2, F2 = mw[1] * g + mb * g * a / L / 2;
    return {F1, F1, F2, F2};
  }
  Linear linear() const override {
    const int n = 7;
    Linear r{Mat::Zero(n, n), Mat::Zero(n, n), Mat::Zero(n, n)};
    r.M.diagonal() << mb, Ib[1], Ib[0], mw[0], mw[0], mw[1], mw[1];
    for (int j = 0; j < 4; ++j) {
      const int i = j / 2;
      const double X = i == 0 ? a : a - L, y = (j % 2 == 0 ? 1 : -1) * tr[i] / 2;
      const Vec d = coeffs(n, {{0, 1}, {1, -X}, {2, y}, {3 + j, -1}});
      add(r.K, ks[i], d);
      add(r.C, cs[i], d);
      add(r.K, kt[i], coeffs(n, {{3 + j, 1}}));
      add(r.C, ct[i], coeffs(n, {{3 + j, 1}}));
    }
    return r;
  }
  double energy(const Vec& q, const Vec& qd) const override {
    const BodyPose b(a, R0, h, q[0], q[1], q[2], qd[0], qd[1], qd[2]);
    double E = b.kinetic(mb, Ib) + g * mb * b.p.z();
    for (int j = 0; j < 4; ++j) {
      const int i = j / 2;
      const double X = i == 0 ? a : a - L, y = (j % 2 == 0 ? 1 : -1) * tr[i] / 2;
      const V3 c(i == 0 ? 0.0 : -L, y, R0 + q[3 + j]);
      E += 0.5 * mw[i] * qd[3 + j] * qd[3 + j] + g * mw[i] * c.z();
      E += spring_energy(ks[i], l0[i], b.point(V3(X, y, 0)), c) + tyre_energy(kt[i], R0, c.z());
    }
    return E;
  }

 private:
  double g, L, a, h, R0, mb, mw[2], tr[2], ks[2], cs[2], kt[2], ct[2], l0[2];
  V3 Ib;
};

inline std::unique_ptr<HandModel> make_hand(const std::string& name, const vehicle::MultibodyModel& m) {
  if (name == "truck_3d") return std::make_unique<TwoAxleRigid>(m, true);
  if (name == "city_bus_3d") return std::make_unique<TwoAxleRigid>(m, false);
  if (name == "truck_3axle_3d") return std::make_unique<ThreeAxleBogie>(m);
  if (name == "car_3d") return std::make_unique<FourWheelIndependent>(m);
  throw std::runtime_error("no hand model for " + name);
}

/// The shipped 3D models.
inline const std::vector<std::string>& models_3d() {
  static const std::vector<std::string> n = {"truck_3d", "truck_3axle_3d", "city_bus_3d", "car_3d"};
  return n;
}

}  // namespace roadvib::test::hand3d
