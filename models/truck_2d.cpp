// models/truck_2d.cpp — the paper's half-truck (Ducarne, Ainalis, Kouroussis, Fig. 1; Lombaert's Volvo FL6
// case): car body in bounce and pitch on front and rear suspensions over two unsprung axles on tyres.
// Master DoF imposed: the front axle position x = x0 + v t and both wheel spins (x - x0) / R0; slave DoF
// free: body bounce z_body_m, pitch theta_body_rad (about +y, x forward, z up: positive = nose down),
// axle bounces z_axle1_m (front), z_axle2_m (rear). Data: the validation case's representative truck.
#include <cstdio>

#include "roadvib/codegen/model.hpp"

int main(int argc, char** argv) {
  using namespace roadvib::codegen;
  // Defaults as plain doubles first: the suspension free lengths follow from them (see below).
  const double wheelbase = 4.30, cg_behind = 2.60, cg_height = 1.20, m_body = 10500.0;
  const double k_susp1 = 300e3, k_susp2 = 600e3, g = 9.81;
  // Sprung static loads per axle by moment balance about the centre of gravity.
  const double F1_sprung = m_body * g * (wheelbase - cg_behind) / wheelbase;
  const double F2_sprung = m_body * g * cg_behind / wheelbase;
  // Free lengths such that a spring of length cg_height carries its static load: the static
  // equilibrium then has z_body ~ z_axle ~ -(tyre compression) ~ 0 and theta ~ 0.
  const double l_susp1 = cg_height + F1_sprung / k_susp1, l_susp2 = cg_height + F2_sprung / k_susp2;
  char desc[400];
  std::snprintf(desc, sizeof desc,
                "Two-axle truck, 2D half-truck (body bounce and pitch, two axles); suspension free lengths "
                "l_susp1_m = cg_height_m + F1_sprung/k_susp1_N_m = %.6f m and l_susp2_m = %.6f m from the "
                "default sprung axle loads %.1f N and %.1f N (moment balance, g = 9.81 m/s^2)",
                l_susp1, l_susp2, F1_sprung, F2_sprung);
  Model m("truck_2d", desc);
  const std::string rep = "representative";
  auto v = m.parameter("speed_m_s", 30.0 / 3.6, "m/s", "forward speed (30 km/h)", "seed");
  auto x0 = m.parameter("x0_m", -15.0, "m", "front axle position at t = 0", rep);
  auto L = m.parameter("wheelbase_m", wheelbase, "m", "wheelbase", rep);
  auto a = m.parameter("cg_behind_front_m", cg_behind, "m", "centre of gravity of the sprung mass behind the front axle", rep);
  auto h = m.parameter("cg_height_m", cg_height, "m", "centre of gravity of the sprung mass above the axles", rep);
  auto mb = m.parameter("m_body_kg", m_body, "kg", "sprung mass", rep);
  auto Ib = m.parameter("I_pitch_kg_m2", 30000.0, "kg m^2", "pitch moment of inertia of the sprung mass", rep);
  auto m1 = m.parameter("m_axle1_kg", 600.0, "kg", "front unsprung mass (axle and wheels)", rep);
  auto m2 = m.parameter("m_axle2_kg", 1000.0, "kg", "rear unsprung mass (axle and wheels)", rep);
  auto I1 = m.parameter("I_wheel1_kg_m2", 20.0, "kg m^2", "spin moment of inertia of the front wheels", rep);
  auto I2 = m.parameter("I_wheel2_kg_m2", 40.0, "kg m^2", "spin moment of inertia of the rear wheels", rep);
  auto ks1 = m.parameter("k_susp1_N_m", k_susp1, "N/m", "front suspension stiffness (per axle)", rep);
  auto ks2 = m.parameter("k_susp2_N_m", k_susp2, "N/m", "rear suspension stiffness (per axle)", rep);
  auto cs1 = m.parameter("c_susp1_N_s_m", 10e3, "N s/m", "front suspension damping (per axle)", rep);
  auto cs2 = m.parameter("c_susp2_N_s_m", 20e3, "N s/m", "rear suspension damping (per axle)", rep);
  auto kt1 = m.parameter("k_tyre1_N_m", 2000e3, "N/m", "front tyre radial stiffness (per axle)", rep);
  auto kt2 = m.parameter("k_tyre2_N_m", 4000e3, "N/m", "rear tyre radial stiffness (per axle, dual tyres)", rep);
  auto ct1 = m.parameter("c_tyre1_N_s_m", 2e3, "N s/m", "front tyre radial damping (per axle)", rep);
  auto ct2 = m.parameter("c_tyre2_N_s_m", 4e3, "N s/m", "rear tyre radial damping (per axle)", rep);
  auto R0 = m.parameter("R0_m", 0.50, "m", "tyre unloaded radius", rep);
  auto l1 = m.parameter("l_susp1_m", l_susp1, "m", "front suspension free length (cg_height + static compression)", rep);
  auto l2 = m.parameter("l_susp2_m", l_susp2, "m", "rear suspension free length (cg_height + static compression)", rep);

  auto zb = m.free("z_body_m", "m");
  auto th = m.free("theta_body_rad", "rad");
  auto z1 = m.free("z_axle1_m", "m");
  auto z2 = m.free("z_axle2_m", "m");
  auto x = m.imposed("x_m", "m", x0 + v * m.time());
  auto phi1 = m.imposed("phi_wheel1_rad", "rad", (x - x0) / R0);
  auto phi2 = m.imposed("phi_wheel2_rad", "rad", (x - x0) / R0);

  auto& body = m.body("body", mb, Inertia::diagonal(0, Ib, 0), m.ground(),
                      Transform::translate(x - a, 0, R0 + h + zb) * Transform::rot_y(th));
  auto& axle1 = m.body("axle1", m1, Inertia::diagonal(0, I1, 0), m.ground(),
                       Transform::translate(x, 0, R0 + z1) * Transform::rot_y(phi1));
  auto& axle2 = m.body("axle2", m2, Inertia::diagonal(0, I2, 0), m.ground(),
                       Transform::translate(x - L, 0, R0 + z2) * Transform::rot_y(phi2));
  // Suspension mounts on the body at centre-of-gravity height above each axle.
  m.point("susp1_top", body, {a, 0, 0});
  m.point("susp2_top", body, {-(L - a), 0, 0});
  m.point("axle1_centre", axle1, {0, 0, 0});
  m.point("axle2_centre", axle2, {0, 0, 0});
  m.spring_damper("suspension1", "susp1_top", "axle1_centre", ks1, cs1, l1);
  m.spring_damper("suspension2", "susp2_top", "axle2_centre", ks2, cs2, l2);
  m.tyre("tyre1", "axle1_centre", kt1, ct1, R0);
  m.tyre("tyre2", "axle2_centre", kt2, ct2, R0);
  return m.main(argc, argv);
}
