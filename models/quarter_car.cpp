// models/quarter_car.cpp — quarter car: a sprung mass on a suspension over an unsprung mass (wheel) on a
// tyre, both moving vertically; the forward position x and the wheel spin are imposed (constant speed).
// Data: one front corner of the validation truck (representative values, not the measured truck).
#include "roadvib/codegen/model.hpp"

int main(int argc, char** argv) {
  using namespace roadvib::codegen;
  Model m("quarter_car", "Quarter car: sprung mass on a suspension over a wheel on a tyre");
  auto ms = m.parameter("m_sprung_kg", 2625.0, "kg", "sprung mass (a quarter of the truck body)", "representative");
  auto mu = m.parameter("m_unsprung_kg", 300.0, "kg", "unsprung mass (half a front axle)", "representative");
  auto Iw = m.parameter("I_wheel_kg_m2", 10.0, "kg m^2", "wheel spin moment of inertia", "representative");
  auto ks = m.parameter("k_susp_N_m", 150e3, "N/m", "suspension stiffness", "representative");
  auto cs = m.parameter("c_susp_N_s_m", 5e3, "N s/m", "suspension damping", "representative");
  auto kt = m.parameter("k_tyre_N_m", 1000e3, "N/m", "tyre radial stiffness", "representative");
  auto ct = m.parameter("c_tyre_N_s_m", 1e3, "N s/m", "tyre radial damping", "representative");
  auto R0 = m.parameter("R0_m", 0.50, "m", "tyre unloaded radius", "representative");
  auto l0 = m.parameter("l_susp_m", 0.60, "m", "suspension free length", "representative");
  auto v = m.parameter("speed_m_s", 30.0 / 3.6, "m/s", "forward speed", "seed");
  auto x0 = m.parameter("x0_m", -10.0, "m", "axle position at t = 0", "representative");
  auto x = m.imposed("x_m", "m", x0 + v * m.time());  // master DoF, explicit in time
  auto phi = m.imposed("phi_wheel_rad", "rad", (x - x0) / R0);  // rolling without slip
  auto zs = m.free("z_sprung_m", "m");
  auto zu = m.free("z_unsprung_m", "m");
  auto& body = m.body("sprung", ms, Inertia::diagonal(0, 0, 0), m.ground(), Transform::translate(x, 0, zs + l0 + R0));
  auto& wheel = m.body("wheel", mu, Inertia::diagonal(0, Iw, 0), m.ground(),
                       Transform::translate(x, 0, zu + R0) * Transform::rot_y(phi));
  m.point("body_mount", body, {0, 0, 0});
  m.point("axle1_centre", wheel, {0, 0, 0});
  m.spring_damper("suspension1", "body_mount", "axle1_centre", ks, cs, l0);
  m.tyre("tyre1", "axle1_centre", kt, ct, R0);
  return m.main(argc, argv);
}
