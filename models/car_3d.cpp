// models/car_3d.cpp — a passenger car, 3D full-vehicle ride model: the body in bounce, pitch and roll on
// four independent corner suspensions (vertical spring-dampers at the wheel rates), each wheel in bounce
// on its tyre: 7 free DoF. x and the four wheel spins are imposed (rolling without slip). The wheels
// move vertically in the ground frame (the suspension linkages are represented by their wheel rates).
// Angles: body pitch theta about +y (positive = nose down), then roll phi about the pitched +x
// (positive = left side up). All data representative (a 1.5 t mid-size car, 205/55 R16 tyres).
#include <cstdio>
#include <string>

#include "roadvib/codegen/model.hpp"

int main(int argc, char** argv) {
  using namespace roadvib::codegen;
  const double wheelbase = 2.70, cg_behind = 1.10, cg_height = 0.24, m_body = 1350.0, g = 9.81;
  const double m_wheel1 = 40.0, m_wheel2 = 35.0;  // per wheel: wheel, tyre, brake, hub and link shares
  // Wheel rates (per corner) for ride frequencies about 1.2 Hz front and 1.35 Hz rear (rear higher, the
  // usual flat-ride choice): k = m_corner (2 pi f)^2 with the sprung corner masses 400 kg and 275 kg gives
  // 22.7 and 19.8 kN/m, rounded up to 24 and 21 kN/m (1.23 and 1.39 Hz on the springs alone).
  const double k_susp1 = 24e3, k_susp2 = 21e3;
  const double F1_sprung = m_body * g * (wheelbase - cg_behind) / wheelbase;  // both front corners
  const double F2_sprung = m_body * g * cg_behind / wheelbase;
  const double l_susp1 = cg_height + (F1_sprung / 2) / k_susp1, l_susp2 = cg_height + (F2_sprung / 2) / k_susp2;
  // Sprung inertias (representative): pitch with the dynamic index k_y^2 / (a b) = 1 (k_y = 1.33 m);
  // roll radius of gyration 0.58 m; yaw radius of gyration 1.40 m.
  const double I_pitch = m_body * cg_behind * (wheelbase - cg_behind), I_roll = m_body * 0.58 * 0.58;
  const double I_yaw = m_body * 1.40 * 1.40;
  char desc[1600];
  std::snprintf(desc, sizeof desc,
                "Passenger car, 3D full-vehicle ride model with four independent wheels (body bounce, pitch and "
                "roll; four wheel bounces: 7 free DoF). Free: z_body_m, theta_body_rad, phi_body_rad, z_wheel1_m "
                "(front left), z_wheel2_m (front right), z_wheel3_m (rear left), z_wheel4_m (rear right); imposed: "
                "x_m and the four wheel spins (rolling without slip). The wheels move vertically; each corner's "
                "suspension is a vertical spring-damper at its wheel rate (%.0f and %.0f kN/m for ride frequencies "
                "about 1.2 and 1.35 Hz), no anti-roll bars. Data representative for a mid-size car: %.0f kg "
                "(sprung %.0f kg), wheelbase 2.7 m, track 1.55 m, 59/41 axle load split, 205/55 R16 tyres "
                "(R0 = 0.316 m, 200 kN/m); sprung inertias pitch %.0f kg m^2 (dynamic index 1), roll %.0f kg m^2 "
                "(radius of gyration 0.58 m), yaw %.0f kg m^2 (1.40 m). Spring mounts at the centre-of-gravity "
                "height, free lengths %.6f m and %.6f m = cg_height_m + static compression.",
                k_susp1 / 1e3, k_susp2 / 1e3, m_body + 2 * (m_wheel1 + m_wheel2), m_body, I_pitch, I_roll, I_yaw,
                l_susp1, l_susp2);
  Model m("car_3d", desc);
  const std::string rep = "representative";
  auto v = m.parameter("speed_m_s", 30.0 / 3.6, "m/s", "forward speed (30 km/h)", rep);
  auto x0 = m.parameter("x0_m", -10.0, "m", "front axle position at t = 0", rep);
  auto L = m.parameter("wheelbase_m", wheelbase, "m", "wheelbase", rep);
  auto a = m.parameter("cg_behind_front_m", cg_behind, "m", "centre of gravity of the sprung mass behind the front axle", rep);
  auto h = m.parameter("cg_height_m", cg_height, "m", "centre of gravity of the sprung mass above the wheel centres (0.56 m above the road)", rep);
  auto mb = m.parameter("m_body_kg", m_body, "kg", "sprung mass", rep);
  auto Ip = m.parameter("I_pitch_kg_m2", I_pitch, "kg m^2", "pitch moment of inertia of the sprung mass (m a b: dynamic index 1)", rep);
  auto Ir = m.parameter("I_roll_kg_m2", I_roll, "kg m^2", "roll moment of inertia of the sprung mass (radius of gyration 0.58 m)", rep);
  auto Iy = m.parameter("I_yaw_kg_m2", I_yaw, "kg m^2", "yaw moment of inertia of the sprung mass (radius of gyration 1.40 m)", rep);
  auto tw1 = m.parameter("track_width1_m", 1.55, "m", "front track", rep);
  auto tw2 = m.parameter("track_width2_m", 1.55, "m", "rear track", rep);
  auto R0 = m.parameter("R0_m", 0.316, "m", "tyre unloaded radius (205/55 R16)", rep);
  const double mw[2] = {m_wheel1, m_wheel2}, Iw[2] = {1.2, 1.0}, ks[2] = {k_susp1, k_susp2};
  const double cs[2] = {1800.0, 1400.0}, kt[2] = {200e3, 200e3}, ct[2] = {150.0, 150.0}, l0[2] = {l_susp1, l_susp2};
  Expr mwp[2], Iwp[2], ksp[2], csp[2], ktp[2], ctp[2], lp[2];
  for (int i = 0; i < 2; ++i) {
    const std::string n = std::to_string(i + 1), where = i == 0 ? "front" : "rear";
    mwp[i] = m.parameter("m_wheel" + n + "_kg", mw[i], "kg", where + " unsprung mass per wheel", rep);
    Iwp[i] = m.parameter("I_wheel" + n + "_kg_m2", Iw[i], "kg m^2", where + " wheel spin moment of inertia (one wheel)", rep);
    ksp[i] = m.parameter("k_susp" + n + "_per_side_N_m", ks[i], "N/m", where + " suspension wheel rate per side", rep);
    csp[i] = m.parameter("c_susp" + n + "_per_side_N_s_m", cs[i], "N s/m", where + " damping at the wheel per side (body damping ratios 0.25 to 0.34)", rep);
    ktp[i] = m.parameter("k_tyre" + n + "_per_side_N_m", kt[i], "N/m", where + " tyre radial stiffness (one tyre)", rep);
    ctp[i] = m.parameter("c_tyre" + n + "_per_side_N_s_m", ct[i], "N s/m", where + " tyre radial damping (one tyre)", rep);
    lp[i] = m.parameter("l_susp" + n + "_m", l0[i], "m", where + " suspension free length (cg_height + static compression)", rep);
  }

  auto zb = m.free("z_body_m", "m");
  auto th = m.free("theta_body_rad", "rad");
  auto phb = m.free("phi_body_rad", "rad");
  Expr zw[4];
  for (int j = 0; j < 4; ++j) zw[j] = m.free("z_wheel" + std::to_string(j + 1) + "_m", "m");
  auto x = m.imposed("x_m", "m", x0 + v * m.time());
  auto& body = m.body("body", mb, Inertia::diagonal(Ir, Ip, Iy), m.ground(),
                      Transform::translate(x - a, 0, R0 + h + zb) * Transform::rot_y(th) * Transform::rot_x(phb));
  // Wheels front to rear, within an axle left (+y) then right (-y).
  const char* names[4] = {"front_left", "front_right", "rear_left", "rear_right"};
  for (int j = 0; j < 4; ++j) {
    const int i = j / 2;  // axle index
    const std::string n = std::to_string(j + 1);
    const Expr y = (j % 2 == 0 ? 1 : -1) * (i == 0 ? tw1 : tw2) / 2;
    const Expr xw = i == 0 ? x : x - L;
    auto spin = m.imposed("phi_wheel" + n + "_rad", "rad", (x - x0) / R0);
    auto& wheel = m.body(std::string("wheel_") + names[j], mwp[i], Inertia::diagonal(0, Iwp[i], 0), m.ground(),
                         Transform::translate(xw, y, R0 + zw[j]) * Transform::rot_y(spin));
    m.point("wheel" + n + "_centre", wheel, {0, 0, 0});
    m.point("susp" + n + "_top", body, {i == 0 ? a : a - L, y, 0});
    m.spring_damper(std::string("suspension_") + names[j], "susp" + n + "_top", "wheel" + n + "_centre", ksp[i], csp[i], lp[i]);
  }
  for (int j = 0; j < 4; ++j) {
    const std::string n = std::to_string(j + 1);
    m.tyre(std::string("tyre_") + names[j], "wheel" + n + "_centre", ktp[j / 2], ctp[j / 2], R0);
  }
  return m.main(argc, argv);
}
