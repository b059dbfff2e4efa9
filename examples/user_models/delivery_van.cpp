// A delivery van in 3D, the README's walk-through model: the body in bounce, pitch and roll on four corner
// suspensions over four independent wheels (7 free coordinates). x forward, y to the left, z up.
// Representative data of a 3.5 t van; not a measured vehicle.
#include <cstdio>

#include "roadvib/codegen/model.hpp"

int main(int argc, char** argv) {
  using namespace roadvib::codegen;
  // Plain numbers first: the suspension free lengths follow from the static corner loads.
  const double mass = 2800.0, wheelbase = 3.5, cg_behind = 1.6, cg_height = 0.6, g = 9.81;
  const double k_front = 60e3, k_rear = 90e3;
  const double load_front = mass * g * (wheelbase - cg_behind) / wheelbase / 2, load_rear = mass * g * cg_behind / wheelbase / 2;
  char desc[300];
  std::snprintf(desc, sizeof desc,
                "Delivery van, 3D: body bounce, pitch and roll on four independent wheels (walk-through model; "
                "representative 3.5 t van, sprung corner loads %.0f N front, %.0f N rear)",
                load_front, load_rear);
  Model m("delivery_van", desc);
  const std::string rep = "representative";
  auto v = m.parameter("speed_m_s", 30.0 / 3.6, "m/s", "forward speed (the run sets it from --speed-kmh)", "source");
  auto x0 = m.parameter("x0_m", -8.0, "m", "front axle position at t = 0", rep);
  auto L = m.parameter("wheelbase_m", wheelbase, "m", "wheelbase", rep);
  auto a = m.parameter("cg_behind_front_m", cg_behind, "m", "centre of gravity behind the front axle", rep);
  auto h = m.parameter("cg_height_m", cg_height, "m", "centre of gravity above the wheel centres", rep);
  auto T = m.parameter("track_m", 1.7, "m", "wheel centre to wheel centre across an axle", rep);
  auto mb = m.parameter("m_body_kg", mass, "kg", "sprung mass", rep);
  auto Ip = m.parameter("I_pitch_kg_m2", 4500.0, "kg m^2", "pitch moment of inertia of the body", rep);
  auto Ir = m.parameter("I_roll_kg_m2", 1200.0, "kg m^2", "roll moment of inertia of the body", rep);
  auto mw = m.parameter("m_wheel_kg", 60.0, "kg", "unsprung mass per wheel", rep);
  auto Iw = m.parameter("I_wheel_kg_m2", 1.2, "kg m^2", "spin moment of inertia per wheel", rep);
  auto kf = m.parameter("k_susp_front_N_m", k_front, "N/m", "front suspension stiffness per wheel", rep);
  auto kr = m.parameter("k_susp_rear_N_m", k_rear, "N/m", "rear suspension stiffness per wheel", rep);
  auto cf = m.parameter("c_susp_front_N_s_m", 2.0e3, "N s/m", "front suspension damping per wheel", rep);
  auto cr = m.parameter("c_susp_rear_N_s_m", 2.5e3, "N s/m", "rear suspension damping per wheel", rep);
  auto lf = m.parameter("l_susp_front_m", cg_height + load_front / k_front, "m", "front spring free length", rep);
  auto lr = m.parameter("l_susp_rear_m", cg_height + load_rear / k_rear, "m", "rear spring free length", rep);
  auto kt = m.parameter("k_tyre_N_m", 300e3, "N/m", "tyre radial stiffness", rep);
  auto ct = m.parameter("c_tyre_N_s_m", 300.0, "N s/m", "tyre radial damping", rep);
  auto R0 = m.parameter("R0_m", 0.35, "m", "tyre unloaded radius", rep);

  auto zb = m.free("z_body_m", "m");
  auto pitch = m.free("theta_body_rad", "rad");  // about +y: positive = nose down
  auto roll = m.free("phi_body_rad", "rad");     // about +x: positive = left side up
  auto x = m.imposed("x_m", "m", x0 + v * m.time());
  auto spin = m.imposed("phi_spin_rad", "rad", (x - x0) / R0);  // rolling without slip

  auto& body = m.body("body", mb, Inertia::diagonal(Ir, Ip, 0), m.ground(),
                      Transform::translate(x - a, 0, R0 + h + zb) * Transform::rot_y(pitch) * Transform::rot_x(roll));
  // The four corners, front to rear and left to right: (name, distance behind the front axle, y, spring).
  struct Corner { const char* name; Expr behind, y, k, c, l0; };
  const Corner corners[] = {{"front_left", 0, T / 2, kf, cf, lf}, {"front_right", 0, -T / 2, kf, cf, lf},
                            {"rear_left", L, T / 2, kr, cr, lr},  {"rear_right", L, -T / 2, kr, cr, lr}};
  for (const auto& c : corners) {
    const std::string n = c.name;
    auto z = m.free("z_" + n + "_m", "m");
    auto& wheel = m.body(n, mw, Inertia::diagonal(0, Iw, 0), m.ground(),
                         Transform::translate(x - c.behind, c.y, R0 + z) * Transform::rot_y(spin));
    m.point(n + "_mount", body, {a - c.behind, c.y, 0});  // on the body at centre-of-gravity height
    m.point(n + "_centre", wheel, {0, 0, 0});
    m.spring_damper(n + "_suspension", n + "_mount", n + "_centre", c.k, c.c, c.l0);
    m.tyre(n + "_tyre", n + "_centre", kt, ct, R0);
  }
  return m.main(argc, argv);
}
