// models/city_bus_3d.cpp — a two-axle 12 m low-floor city bus on air springs, 3D: the body in bounce,
// pitch and roll on a left and a right air spring with damper per axle, over a rigid front axle and a
// rigid drive axle with dual tyres, each axle in bounce and roll. x and the wheel spins are imposed.
// Angles: body pitch theta about +y (positive = nose down), then roll phi about the pitched +x
// (positive = left side up). All data representative (a fully laden 18 t, 12 m bus); no anti-roll bars.
#include <cstdio>
#include <string>

#include "roadvib/codegen/model.hpp"
#include "roadvib/codegen/parts.hpp"

int main(int argc, char** argv) {
  using namespace roadvib::codegen;
  // Laden bus: 18 t gross, front axle 6.5 t, rear (drive) axle 11.5 t (the usual EU drive-axle limit).
  const double wheelbase = 5.90, cg_behind = 3.75, cg_height = 0.75, m_body = 16050.0, g = 9.81;
  const double m_axle1 = 650.0, m_axle2 = 1300.0;
  // Air springs, per side (rear: the two bellows of a side as one). Gas-spring stiffness with the
  // effective area A constant: p V^n = const gives dp/dz = n p_abs A / V, so k = dF/dz = n p_abs A^2 / V.
  // Front: 28.7 kN per side at 5 bar gauge -> A = 0.057 m^2; n = 1.4, p_abs = 6 bar, V = 20 l: 138 kN/m.
  // Rear: 2 bellows of 25 kN (A = 0.050 m^2), V = 17 l each: 2 x 124 kN/m = 247 kN/m. Both give corner
  // frequencies of 1.1 Hz on the springs alone (about 1 Hz with the tyres in series), the usual range of
  // air-sprung vehicles.
  const double k_susp1 = 140e3, k_susp2 = 245e3;
  const double F1_sprung = m_body * g * (wheelbase - cg_behind) / wheelbase;  // both front springs
  const double F2_sprung = m_body * g * cg_behind / wheelbase;
  const double l_susp1 = cg_height + (F1_sprung / 2) / k_susp1, l_susp2 = cg_height + (F2_sprung / 2) / k_susp2;
  // Inertias of the sprung mass (representative): pitch with a radius of gyration of 3.3 m (a uniform
  // 12 m body would give 12 / sqrt(12) = 3.46 m); roll from a uniform box 2.55 m wide and 2.7 m high,
  // I_xx = m (w^2 + h^2) / 12; yaw from the pitch inertia as I_zz = I_yy (L^2 + w^2) / (L^2 + h^2), L = 12 m.
  const double I_pitch = m_body * 3.3 * 3.3, box_l = 12.0, box_w = 2.55, box_h = 2.7;
  const double I_roll = m_body * (box_w * box_w + box_h * box_h) / 12.0;
  const double I_yaw = I_pitch * (box_l * box_l + box_w * box_w) / (box_l * box_l + box_h * box_h);
  char desc[1600];
  std::snprintf(desc, sizeof desc,
                "Two-axle 12 m city bus on air springs, 3D (body bounce, pitch and roll; each axle's bounce and "
                "roll: 7 free DoF). Free: z_body_m, theta_body_rad, phi_body_rad, z_axle1_m, phi_axle1_rad, "
                "z_axle2_m, phi_axle2_rad; imposed: x_m and the wheel spins (rolling without slip). Data "
                "representative for a fully laden low-floor bus: 18 t gross, front axle 6.5 t, drive axle 11.5 t "
                "on dual 275/70 R22.5 tyres (R0 = 0.48 m, about 0.9 MN/m each); air springs per side %.0f kN/m "
                "(front) and %.0f kN/m (rear, two bellows) from k = n p_abs A^2 / V (n = 1.4, 6 bar absolute, "
                "20 and 17 litres), a body bounce near 1 Hz; dampers for body damping ratios 0.13 (roll) to 0.21 (bounce); "
                "sprung inertias pitch %.0f kg m^2 (radius of gyration 3.3 m), roll %.0f kg m^2 (box 2.55 m x "
                "2.7 m), yaw %.0f kg m^2; no anti-roll bars. Spring mounts at the centre-of-gravity height, "
                "free lengths %.6f m and %.6f m = cg_height_m + static compression.",
                k_susp1 / 1e3, k_susp2 / 1e3, I_pitch, I_roll, I_yaw, l_susp1, l_susp2);
  Model m("city_bus_3d", desc);
  const std::string rep = "representative";
  auto v = m.parameter("speed_m_s", 30.0 / 3.6, "m/s", "forward speed (30 km/h)", rep);
  auto x0 = m.parameter("x0_m", -15.0, "m", "front axle position at t = 0", rep);
  auto L = m.parameter("wheelbase_m", wheelbase, "m", "wheelbase", rep);
  auto a = m.parameter("cg_behind_front_m", cg_behind, "m", "centre of gravity of the sprung mass behind the front axle", rep);
  auto h = m.parameter("cg_height_m", cg_height, "m", "centre of gravity of the sprung mass above the axles (1.23 m above the road)", rep);
  auto mb = m.parameter("m_body_kg", m_body, "kg", "sprung mass (laden)", rep);
  auto Ip = m.parameter("I_pitch_kg_m2", I_pitch, "kg m^2", "pitch moment of inertia of the sprung mass (radius of gyration 3.3 m)", rep);
  auto Ir = m.parameter("I_roll_kg_m2", I_roll, "kg m^2", "roll moment of inertia of the sprung mass (box 2.55 m x 2.7 m)", rep);
  auto Iy = m.parameter("I_yaw_kg_m2", I_yaw, "kg m^2", "yaw moment of inertia of the sprung mass", rep);
  auto m1 = m.parameter("m_axle1_kg", m_axle1, "kg", "front unsprung mass (rigid axle and wheels)", rep);
  auto m2 = m.parameter("m_axle2_kg", m_axle2, "kg", "rear unsprung mass (drive axle and dual wheels)", rep);
  auto I1 = m.parameter("I_wheel1_kg_m2", 24.0, "kg m^2", "spin moment of inertia of the front wheels (both)", rep);
  auto I2 = m.parameter("I_wheel2_kg_m2", 48.0, "kg m^2", "spin moment of inertia of the rear wheels (all four)", rep);
  // Axle roll: front two wheels of about 120 kg near +-1.05 m (265 kg m^2) plus the beam; rear four wheels
  // of about 100 kg near +-0.9 m (324 kg m^2) plus the housing (about 180 kg m^2).
  auto Ir1 = m.parameter("I_roll_axle1_kg_m2", 330.0, "kg m^2", "roll (and yaw) moment of inertia of the front axle with its wheels", rep);
  auto Ir2 = m.parameter("I_roll_axle2_kg_m2", 500.0, "kg m^2", "roll (and yaw) moment of inertia of the rear axle with its wheels", rep);
  auto tw1 = m.parameter("track_width1_m", 2.10, "m", "front track (tyre centres)", rep);
  auto tw2 = m.parameter("track_width2_m", 1.80, "m", "rear track (dual pair centres)", rep);
  auto s1 = m.parameter("spring_track1_m", 1.30, "m", "lateral distance between the front left and right air springs", rep);
  auto s2 = m.parameter("spring_track2_m", 1.10, "m", "lateral distance between the rear left and right air springs", rep);
  auto ks1 = m.parameter("k_susp1_per_side_N_m", k_susp1, "N/m", "front air spring stiffness per side (n p_abs A^2 / V)", rep);
  auto ks2 = m.parameter("k_susp2_per_side_N_m", k_susp2, "N/m", "rear air spring stiffness per side (two bellows)", rep);
  auto cs1 = m.parameter("c_susp1_per_side_N_s_m", 10e3, "N s/m", "front damper per side (body bounce damping ratio about 0.2)", rep);
  auto cs2 = m.parameter("c_susp2_per_side_N_s_m", 18e3, "N s/m", "rear damper per side (body bounce damping ratio about 0.2)", rep);
  auto kt1 = m.parameter("k_tyre1_per_side_N_m", 900e3, "N/m", "front tyre radial stiffness per side (one 275/70 R22.5)", rep);
  auto kt2 = m.parameter("k_tyre2_per_side_N_m", 1800e3, "N/m", "rear tyre radial stiffness per side (dual pair as one)", rep);
  auto ct1 = m.parameter("c_tyre1_per_side_N_s_m", 1e3, "N s/m", "front tyre radial damping per side", rep);
  auto ct2 = m.parameter("c_tyre2_per_side_N_s_m", 2e3, "N s/m", "rear tyre radial damping per side (dual pair)", rep);
  auto R0 = m.parameter("R0_m", 0.48, "m", "tyre unloaded radius (275/70 R22.5)", rep);
  auto l1 = m.parameter("l_susp1_m", l_susp1, "m", "front air spring free length (cg_height + static compression)", rep);
  auto l2 = m.parameter("l_susp2_m", l_susp2, "m", "rear air spring free length (cg_height + static compression)", rep);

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
  // Air springs mounted on the body at centre-of-gravity height above each axle's seats; the axles (beam and
  // wheels spinning together) with their air springs and tyres, front to rear.
  spring_mounts(m, body, "1", a, s1);
  spring_mounts(m, body, "2", -(L - a), s2);
  rigid_axle(m, {"1", x, z1, ph1, w1, m1, I1, Ir1, s1, tw1, ks1, cs1, l1, kt1, ct1, R0});
  rigid_axle(m, {"2", x - L, z2, ph2, w2, m2, I2, Ir2, s2, tw2, ks2, cs2, l2, kt2, ct2, R0});
  return m.main(argc, argv);
}
