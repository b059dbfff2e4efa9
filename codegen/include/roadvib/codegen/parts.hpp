// Subsystems of road vehicles written once in the description vocabulary (model.hpp), so that a vehicle
// description is the data of its parts (as Chrono::Vehicle builds a vehicle from subsystem templates):
//   - spring_mounts: the two upper suspension mounts of an axle on the body (or on a bogie beam);
//   - rigid_axle: a beam axle in bounce and roll, spinning with its wheels, on a left and a right
//     spring-damper and a left and a right tyre.
// Names follow one scheme per axle n: points susp{n}_{left,right}_top / _seat and wheel{n}_{left,right}_centre,
// the body axle{n}, force elements suspension{n}_{left,right} and tyre{n}_{left,right} (left = +y).
// Every call passes the description's own source location, so errors name the model file's line.
#pragma once

#include <string>

#include "roadvib/codegen/model.hpp"

namespace roadvib::codegen {

/// The upper mounts susp{n}_left_top and susp{n}_right_top on `on` at (x_m, +-spring_track_m / 2, 0) of its
/// frame (for a body frame at the centre of gravity: mounts at its height, so vertical springs stay vertical
/// to first order).
inline void spring_mounts(Model& m, const Body& on, const std::string& n, const Expr& x_m, const Expr& spring_track_m,
                          Loc loc = Loc::current()) {
  m.point("susp" + n + "_left_top", on, {x_m, spring_track_m / 2, 0}, loc);
  m.point("susp" + n + "_right_top", on, {x_m, -spring_track_m / 2, 0}, loc);
}

/// A beam axle: the body axle{n} at (x, 0, R0 + z) of the ground frame, rolled by `roll` about x and spun by
/// `spin` about its y axis (its wheels spin with it; equal roll and yaw inertias keep the kinetic energy
/// independent of the spin angle), spring seats at +-spring_track/2 and wheel centres at +-wheel_track/2 on
/// its axis, the suspensions from the mounts susp{n}_{left,right}_top (spring_mounts) and the tyres, left
/// then right. The coordinates z and roll are the caller's (declared in the order it wants them).
struct RigidAxle {
  std::string n;                       // the axle's number in the names
  Expr x, z, roll, spin;               // centre x (ground frame), bounce, roll, spin
  Expr mass, spin_inertia, roll_inertia;
  Expr spring_track, wheel_track;
  Expr k_spring, c_spring, l0_spring;  // per side
  Expr k_tyre, c_tyre, R0;             // per side
};

inline void rigid_axle(Model& m, const RigidAxle& a, Loc loc = Loc::current()) {
  const std::string& n = a.n;
  auto& axle = m.body("axle" + n, a.mass, Inertia::diagonal(a.roll_inertia, a.spin_inertia, a.roll_inertia), m.ground(),
                      Transform::translate(a.x, 0, a.R0 + a.z) * Transform::rot_x(a.roll) * Transform::rot_y(a.spin), loc);
  for (const auto& [side, sign] : {std::pair{"left", 1}, std::pair{"right", -1}}) {
    const std::string s = side;
    m.point("susp" + n + "_" + s + "_seat", axle, {0, sign * a.spring_track / 2, 0}, loc);
    m.point("wheel" + n + "_" + s + "_centre", axle, {0, sign * a.wheel_track / 2, 0}, loc);
    m.spring_damper("suspension" + n + "_" + s, "susp" + n + "_" + s + "_top", "susp" + n + "_" + s + "_seat", a.k_spring,
                    a.c_spring, a.l0_spring, loc);
    m.tyre("tyre" + n + "_" + s, "wheel" + n + "_" + s + "_centre", a.k_tyre, a.c_tyre, a.R0, loc);
  }
}

}  // namespace roadvib::codegen
