// models/truck_3d.cpp — the validation half-truck (models/truck_2d.cpp) made three-dimensional: the car
// body in bounce, pitch and roll on a left and a right spring-damper per axle, over two rigid axles in
// bounce and roll, each on a left and a right tyre. In symmetric motion (roll angles zero) it is
// truck_2d exactly: same masses, pitch inertia, geometry, free lengths; each side carries half of
// truck_2d's per-axle stiffness and damping. Master DoF imposed: x = x0 + v t and the wheel spins
// (x - x0) / R0 (one per axle: rolling without slip on a straight path).
// Angles: pitch theta about +y (x forward, y left, z up: positive = nose down, as truck_2d), then roll
// phi about the pitched body's +x (positive = left side up); body frame = Ry(theta) Rx(phi).
#include <cstdio>
#include <string>

#include "roadvib/codegen/model.hpp"
#include "roadvib/codegen/parts.hpp"

int main(int argc, char** argv) {
  using namespace roadvib::codegen;
  // truck_2d's defaults (per axle) as plain doubles: the free lengths follow from them exactly as there.
  const double wheelbase = 4.30, cg_behind = 2.60, cg_height = 1.20, m_body = 10500.0;
  const double k_susp1 = 300e3, k_susp2 = 600e3, g = 9.81;
  const double F1_sprung = m_body * g * (wheelbase - cg_behind) / wheelbase;
  const double F2_sprung = m_body * g * cg_behind / wheelbase;
  // A side spring carries half the axle's sprung load with half its stiffness: the same free length
  // cg_height + F_sprung / k_susp as truck_2d (springs of length cg_height at the design position).
  const double l_susp1 = cg_height + F1_sprung / k_susp1, l_susp2 = cg_height + F2_sprung / k_susp2;
  // Roll inertias (representative): sprung mass as a uniform box 2.4 m wide and 1.9 m high,
  // I_xx = m (w^2 + h^2) / 12, radius of gyration sqrt((2.4^2 + 1.9^2) / 12) = 0.88 m; yaw with the
  // box 7.0 m long and the same width, scaled to the given pitch inertia: I_zz = I_yy (L^2 + w^2) / (L^2 + h^2).
  const double I_pitch = 30000.0, box_l = 7.0, box_w = 2.4, box_h = 1.9;
  const double I_roll = m_body * (box_w * box_w + box_h * box_h) / 12.0;
  const double I_yaw = I_pitch * (box_l * box_l + box_w * box_w) / (box_l * box_l + box_h * box_h);
  char desc[1400];
  std::snprintf(desc, sizeof desc,
                "Two-axle rigid truck, 3D (body bounce, pitch and roll; each axle's bounce and roll: 7 free DoF), "
                "the validation truck truck_2d made three-dimensional. Free: z_body_m, theta_body_rad, phi_body_rad, "
                "z_axle1_m, phi_axle1_rad, z_axle2_m, phi_axle2_rad; imposed: x_m and the wheel spins (rolling "
                "without slip). In symmetric motion it reproduces truck_2d exactly: the same masses, pitch inertia, "
                "geometry and free lengths (l_susp1_m = %.6f m, l_susp2_m = %.6f m), each side with half of "
                "truck_2d's per-axle suspension and tyre stiffness and damping, suspension mounts on the body at "
                "the centre-of-gravity height (springs vertical to first order). Data representative (truck_2d's); "
                "roll inertia of the sprung mass %.0f kg m^2 from a uniform box 2.4 m wide and 1.9 m high (radius "
                "of gyration 0.88 m), yaw inertia %.0f kg m^2; axle roll inertias from the wheels at the track "
                "ends plus the beam; spring tracks 0.90 m and 1.00 m (leaf springs under a frame about 0.85 m wide).",
                l_susp1, l_susp2, I_roll, I_yaw);
  Model m("truck_3d", desc);
  const std::string rep = "representative";
  auto v = m.parameter("speed_m_s", 30.0 / 3.6, "m/s", "forward speed (30 km/h)", "seed");
  auto x0 = m.parameter("x0_m", -15.0, "m", "front axle position at t = 0", rep);
  auto L = m.parameter("wheelbase_m", wheelbase, "m", "wheelbase", rep);
  auto a = m.parameter("cg_behind_front_m", cg_behind, "m", "centre of gravity of the sprung mass behind the front axle", rep);
  auto h = m.parameter("cg_height_m", cg_height, "m", "centre of gravity of the sprung mass above the axles", rep);
  auto mb = m.parameter("m_body_kg", m_body, "kg", "sprung mass", rep);
  auto Ip = m.parameter("I_pitch_kg_m2", I_pitch, "kg m^2", "pitch moment of inertia of the sprung mass", rep);
  auto Ir = m.parameter("I_roll_kg_m2", I_roll, "kg m^2",
                        "roll moment of inertia of the sprung mass (uniform box 2.4 m x 1.9 m: m (w^2 + h^2) / 12)", rep);
  auto Iy = m.parameter("I_yaw_kg_m2", I_yaw, "kg m^2",
                        "yaw moment of inertia of the sprung mass (pitch inertia x (7.0^2 + 2.4^2) / (7.0^2 + 1.9^2))", rep);
  auto m1 = m.parameter("m_axle1_kg", 600.0, "kg", "front unsprung mass (axle and wheels)", rep);
  auto m2 = m.parameter("m_axle2_kg", 1000.0, "kg", "rear unsprung mass (axle and wheels)", rep);
  auto I1 = m.parameter("I_wheel1_kg_m2", 20.0, "kg m^2", "spin moment of inertia of the front wheels (both)", rep);
  auto I2 = m.parameter("I_wheel2_kg_m2", 40.0, "kg m^2", "spin moment of inertia of the rear wheels (all four)", rep);
  // Axle roll: front two wheels of about 150 kg at +-1.0 m (300 kg m^2) plus a 300 kg beam 2 m long
  // (m l^2 / 12 = 100 kg m^2); rear four wheels of about 110 kg near +-0.9 m (356 kg m^2) plus the housing
  // and differential, mostly central (about 200 kg m^2).
  auto Ir1 = m.parameter("I_roll_axle1_kg_m2", 400.0, "kg m^2",
                         "roll (and yaw) moment of inertia of the front axle with its wheels (radius of gyration 0.82 m)", rep);
  auto Ir2 = m.parameter("I_roll_axle2_kg_m2", 550.0, "kg m^2",
                         "roll (and yaw) moment of inertia of the rear axle with its wheels (radius of gyration 0.74 m)", rep);
  auto tw = m.parameter("track_width_m", 2.0, "m", "lateral distance between the left and right tyres (dual pair centres)", rep);
  auto s1 = m.parameter("spring_track1_m", 0.90, "m", "lateral distance between the front left and right springs", rep);
  auto s2 = m.parameter("spring_track2_m", 1.00, "m", "lateral distance between the rear left and right springs", rep);
  auto ks1 = m.parameter("k_susp1_per_side_N_m", k_susp1 / 2, "N/m", "front suspension stiffness per side (half the axle's)", rep);
  auto ks2 = m.parameter("k_susp2_per_side_N_m", k_susp2 / 2, "N/m", "rear suspension stiffness per side (half the axle's)", rep);
  auto cs1 = m.parameter("c_susp1_per_side_N_s_m", 10e3 / 2, "N s/m", "front suspension damping per side", rep);
  auto cs2 = m.parameter("c_susp2_per_side_N_s_m", 20e3 / 2, "N s/m", "rear suspension damping per side", rep);
  auto kt1 = m.parameter("k_tyre1_per_side_N_m", 2000e3 / 2, "N/m", "front tyre radial stiffness per side (one tyre)", rep);
  auto kt2 = m.parameter("k_tyre2_per_side_N_m", 4000e3 / 2, "N/m", "rear tyre radial stiffness per side (dual pair as one)", rep);
  auto ct1 = m.parameter("c_tyre1_per_side_N_s_m", 2e3 / 2, "N s/m", "front tyre radial damping per side", rep);
  auto ct2 = m.parameter("c_tyre2_per_side_N_s_m", 4e3 / 2, "N s/m", "rear tyre radial damping per side (dual pair)", rep);
  auto R0 = m.parameter("R0_m", 0.50, "m", "tyre unloaded radius", rep);
  auto l1 = m.parameter("l_susp1_m", l_susp1, "m", "front suspension free length (cg_height + static compression)", rep);
  auto l2 = m.parameter("l_susp2_m", l_susp2, "m", "rear suspension free length (cg_height + static compression)", rep);

  auto zb = m.free("z_body_m", "m");
  auto th = m.free("theta_body_rad", "rad");
  auto phb = m.free("phi_body_rad", "rad");
  auto z1 = m.free("z_axle1_m", "m");
  auto ph1 = m.free("phi_axle1_rad", "rad");
  auto z2 = m.free("z_axle2_m", "m");
  auto ph2 = m.free("phi_axle2_rad", "rad");
  auto x = m.imposed("x_m", "m", x0 + v * m.time());
  auto w1 = m.imposed("phi_wheel1_rad", "rad", (x - x0) / R0);
  auto w2 = m.imposed("phi_wheel2_rad", "rad", (x - x0) / R0);

  auto& body = m.body("body", mb, Inertia::diagonal(Ir, Ip, Iy), m.ground(),
                      Transform::translate(x - a, 0, R0 + h + zb) * Transform::rot_y(th) * Transform::rot_x(phb));
  // Suspension mounts on the body at centre-of-gravity height above each axle's spring seats; the axles
  // (beam and wheels spinning together) with their suspensions and tyres, front to rear.
  spring_mounts(m, body, "1", a, s1);
  spring_mounts(m, body, "2", -(L - a), s2);
  rigid_axle(m, {"1", x, z1, ph1, w1, m1, I1, Ir1, s1, tw, ks1, cs1, l1, kt1, ct1, R0});
  rigid_axle(m, {"2", x - L, z2, ph2, w2, m2, I2, Ir2, s2, tw, ks2, cs2, l2, kt2, ct2, R0});
  return m.main(argc, argv);
}
