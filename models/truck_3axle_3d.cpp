// models/truck_3axle_3d.cpp — a three-axle rigid truck in 3D (front axle, tandem rear on a balance-beam
// bogie): the car body in bounce, pitch and roll; three rigid axles in bounce and roll; on each side a
// balance beam (the inverted leaf spring of a trunnion bogie) pivoting in pitch on the frame at the
// tandem centre, its ends bearing on the two rear axles through spring-dampers (the leaf's compliance).
// The free beam equalises the loads of the tandem axles. x and the three wheel spins are imposed.
// Angles: body pitch theta about +y (positive = nose down), then roll phi about the pitched +x
// (positive = left side up); each beam's pitch is relative to the body, about the body's y axis.
// Data representative, the 2D model truck_3axle_2d's where it has them.
#include <cstdio>
#include <string>

#include "roadvib/codegen/model.hpp"
#include "roadvib/codegen/parts.hpp"

int main(int argc, char** argv) {
  using namespace roadvib::codegen;
  // truck_3axle_2d's defaults (per axle) as plain doubles; the free lengths follow from them.
  const double wheelbase = 4.80, spread = 1.35, cg_behind = 3.40, cg_height = 1.30, m_body = 20000.0, g = 9.81;
  const double k1 = 400e3, k23 = 700e3;  // per axle, as truck_3axle_2d
  // Balance beams: about 80 kg of leaf pack 1.5 m long each, I_yy = m l^2 / 12.
  const double m_beam = 80.0, I_beam = m_beam * 1.5 * 1.5 / 12.0;
  // Static loads by moment balance about the front axle: the body's weight goes to the front springs
  // and the two trunnions (at the tandem centre); each beam, free in pitch with equal arms, splits its
  // trunnion load plus its own weight equally between its two end springs.
  const double F1_sprung = m_body * g * (wheelbase - cg_behind) / wheelbase;    // both front springs
  const double P_side = m_body * g * cg_behind / wheelbase / 2.0;               // one trunnion
  const double S_spring = (P_side + m_beam * g) / 2.0;                         // one beam-end spring
  const double l1 = cg_height + (F1_sprung / 2.0) / (k1 / 2.0);
  const double l23 = cg_height + S_spring / (k23 / 2.0);
  // Roll and yaw inertias of the sprung mass (representative): uniform box 2.5 m wide and 2.2 m high
  // for roll, I_xx = m (w^2 + h^2) / 12; yaw from the pitch inertia with a box 8.5 m long (the length
  // whose L / sqrt(12) is the pitch radius of gyration 2.45 m): I_zz = I_yy (L^2 + w^2) / (L^2 + h^2).
  const double I_pitch = 120000.0, box_l = 8.5, box_w = 2.5, box_h = 2.2;
  const double I_roll = m_body * (box_w * box_w + box_h * box_h) / 12.0;
  const double I_yaw = I_pitch * (box_l * box_l + box_w * box_w) / (box_l * box_l + box_h * box_h);
  char desc[1600];
  std::snprintf(desc, sizeof desc,
                "Three-axle rigid truck, 3D, tandem rear on a balance-beam bogie (body bounce, pitch and roll; "
                "each axle's bounce and roll; each side's bogie beam pitch: 11 free DoF). Free: z_body_m, "
                "theta_body_rad, phi_body_rad, z_axle1_m, phi_axle1_rad, z_axle2_m, phi_axle2_rad, z_axle3_m, "
                "phi_axle3_rad, theta_bogie_left_rad, theta_bogie_right_rad; imposed: x_m and the wheel spins. "
                "Bogie: on each side a balance beam (the inverted leaf spring of a trunnion bogie, %.0f kg) "
                "pivots on the frame at the tandem centre and bears on the two rear axles through spring-dampers "
                "(the leaf's compliance), so the tandem axles share the load equally; the spring lines are "
                "vertical, of length cg_height_m at the design position (mounts at the centre-of-gravity "
                "height: no first-order geometric terms). Data representative, the 2D model truck_3axle_2d's "
                "per axle (sides half of it), plus roll inertia %.0f kg m^2 (uniform box 2.5 m x 2.2 m) and "
                "yaw inertia %.0f kg m^2; free lengths %.6f m (front) and %.6f m (bogie springs) = "
                "cg_height_m + static compression (spring loads %.1f N and %.1f N).",
                m_beam, I_roll, I_yaw, l1, l23, F1_sprung / 2.0, S_spring);
  Model m("truck_3axle_3d", desc);
  const std::string rep = "representative";
  auto v = m.parameter("speed_m_s", 30.0 / 3.6, "m/s", "forward speed (30 km/h)", rep);
  auto x0 = m.parameter("x0_m", -15.0, "m", "front axle position at t = 0", rep);
  auto L = m.parameter("wheelbase_m", wheelbase, "m", "front axle to tandem centre (the trunnions)", rep);
  auto s = m.parameter("tandem_spread_m", spread, "m", "distance between the tandem axles (beam length between its ends)", rep);
  auto a = m.parameter("cg_behind_front_m", cg_behind, "m", "sprung centre of gravity behind the front axle", rep);
  auto h = m.parameter("cg_height_m", cg_height, "m", "sprung centre of gravity above the axles", rep);
  auto mb = m.parameter("m_body_kg", m_body, "kg", "sprung mass (without the bogie beams)", rep);
  auto Ip = m.parameter("I_pitch_kg_m2", I_pitch, "kg m^2", "pitch moment of inertia of the sprung mass", rep);
  auto Ir = m.parameter("I_roll_kg_m2", I_roll, "kg m^2",
                        "roll moment of inertia of the sprung mass (uniform box 2.5 m x 2.2 m: m (w^2 + h^2) / 12)", rep);
  auto Iy = m.parameter("I_yaw_kg_m2", I_yaw, "kg m^2",
                        "yaw moment of inertia of the sprung mass (pitch inertia x (8.5^2 + 2.5^2) / (8.5^2 + 2.2^2))", rep);
  auto mbeam = m.parameter("m_bogie_beam_kg", m_beam, "kg", "mass of one balance beam (leaf pack), centre at its pivot", rep);
  auto Ibeam = m.parameter("I_bogie_beam_kg_m2", I_beam, "kg m^2", "pitch (and yaw) inertia of one balance beam (1.5 m: m l^2 / 12)", rep);
  auto Ibeam_x = m.parameter("I_bogie_beam_roll_kg_m2", 0.2, "kg m^2", "roll inertia of one balance beam (section about 0.1 m x 0.1 m)", rep);
  auto R0 = m.parameter("R0_m", 0.52, "m", "tyre unloaded radius", rep);
  auto tw1 = m.parameter("track_width1_m", 2.05, "m", "front track (tyre centres)", rep);
  auto tw23 = m.parameter("track_width23_m", 1.85, "m", "rear track of the tandem axles (dual pair centres)", rep);
  auto st1 = m.parameter("spring_track1_m", 0.90, "m", "lateral distance between the front left and right springs", rep);
  auto st23 = m.parameter("spring_track23_m", 1.00, "m", "lateral distance between the left and right bogie beams", rep);
  auto l1p = m.parameter("l_susp1_m", l1, "m", "front suspension free length (cg_height + static compression)", rep);
  auto l23p = m.parameter("l_susp23_m", l23, "m", "bogie spring free length (cg_height + static compression)", rep);

  // Axle data per axle (truck_3axle_2d), force elements per side (half an axle's).
  const double mass[3] = {700.0, 1100.0, 1100.0}, Iw[3] = {25.0, 45.0, 45.0};
  // Axle roll inertias: two (front) or four (rear duals) wheels near the track ends plus the beam or housing.
  const double Iroll_axle[3] = {420.0, 600.0, 600.0};
  const double ks[3] = {k1 / 2, k23 / 2, k23 / 2}, cs[3] = {12e3 / 2, 20e3 / 2, 20e3 / 2};
  const double kt[3] = {2000e3 / 2, 4000e3 / 2, 4000e3 / 2}, ct[3] = {2e3 / 2, 4e3 / 2, 4e3 / 2};

  auto zb = m.free("z_body_m", "m");
  auto th = m.free("theta_body_rad", "rad");
  auto phb = m.free("phi_body_rad", "rad");
  Expr z[3], ph[3];
  for (int i = 0; i < 3; ++i) {
    z[i] = m.free("z_axle" + std::to_string(i + 1) + "_m", "m");
    ph[i] = m.free("phi_axle" + std::to_string(i + 1) + "_rad", "rad");
  }
  auto thl = m.free("theta_bogie_left_rad", "rad");
  auto thr = m.free("theta_bogie_right_rad", "rad");
  auto x = m.imposed("x_m", "m", x0 + v * m.time());
  const Expr xa[3] = {x, x - L + s / 2, x - L - s / 2};  // axle positions, front to rear
  const Expr track[3] = {tw1, tw23, tw23};

  auto& body = m.body("body", mb, Inertia::diagonal(Ir, Ip, Iy), m.ground(),
                      Transform::translate(x - a, 0, R0 + h + zb) * Transform::rot_y(th) * Transform::rot_x(phb));
  // Balance beams: pivot on the body at the tandem centre and the centre-of-gravity height.
  auto& beam_l = m.body("bogie_left", mbeam, Inertia::diagonal(Ibeam_x, Ibeam, Ibeam), body,
                        Transform::translate(a - L, st23 / 2, 0) * Transform::rot_y(thl));
  auto& beam_r = m.body("bogie_right", mbeam, Inertia::diagonal(Ibeam_x, Ibeam, Ibeam), body,
                        Transform::translate(a - L, -st23 / 2, 0) * Transform::rot_y(thr));
  // Upper mounts: the front axle's on the body, the tandem's at the beams' ends (front end over axle 2).
  spring_mounts(m, body, "1", a, st1);
  for (const auto& [n, end] : {std::pair{"2", s / 2}, std::pair{"3", -s / 2}}) {
    m.point(std::string("susp") + n + "_left_top", beam_l, {end, 0, 0});
    m.point(std::string("susp") + n + "_right_top", beam_r, {end, 0, 0});
  }
  const Expr spring_track[3] = {st1, st23, st23};
  // The axles front to rear (beam and wheels spinning together) with their suspensions and tyres.
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    auto spin = m.imposed("phi_wheel" + n + "_rad", "rad", (x - x0) / R0);
    auto mi = m.parameter("m_axle" + n + "_kg", mass[i], "kg", "unsprung mass of axle " + n + " (axle and wheels)", rep);
    auto Ii = m.parameter("I_wheel" + n + "_kg_m2", Iw[i], "kg m^2", "spin moment of inertia of the wheels of axle " + n, rep);
    auto Iri = m.parameter("I_roll_axle" + n + "_kg_m2", Iroll_axle[i], "kg m^2",
                           "roll (and yaw) moment of inertia of axle " + n + " with its wheels", rep);
    auto k = m.parameter("k_susp" + n + "_per_side_N_m", ks[i], "N/m", "suspension stiffness of axle " + n + " per side", rep);
    auto c = m.parameter("c_susp" + n + "_per_side_N_s_m", cs[i], "N s/m", "suspension damping of axle " + n + " per side", rep);
    auto kti = m.parameter("k_tyre" + n + "_per_side_N_m", kt[i], "N/m",
                           "tyre radial stiffness of axle " + n + " per side" + (i ? " (dual pair as one)" : ""), rep);
    auto cti = m.parameter("c_tyre" + n + "_per_side_N_s_m", ct[i], "N s/m", "tyre radial damping of axle " + n + " per side", rep);
    rigid_axle(m, {n, xa[i], z[i], ph[i], spin, mi, Ii, Iri, spring_track[i], track[i], k, c, i == 0 ? l1p : l23p, kti, cti, R0});
  }
  return m.main(argc, argv);
}
