// Symbolic derivation of a model (EasyDyn's virtual power principle; Verlinden, Ben Fekih and Kouroussis 2013):
// body kinematics along the chain of transformations, the residual r = M q'' + h (gravity in h) for
// every coordinate, its Jacobians for the free rows, point kinematics, the imposed schedule, and the
// kinetic and gravity potential energies (a second path to the same equations, for the tests).
// Every coordinate (free and imposed) is a symbol q_j with velocity qd_j and acceleration qdd_j.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <vector>

#include "roadvib/codegen/model_data.hpp"

namespace roadvib::codegen {

using Vec3 = std::array<GiNaC::ex, 3>;
using Mat3 = std::array<GiNaC::ex, 9>;  // column-major: m[r + 3 c]

struct BodyKinematics {
  Mat3 R;                               // rotation body -> ground
  Vec3 pos, vel, acc, omega, alpha;     // of the centre of mass, in the ground frame
};

struct PointExprs {
  Vec3 pos, vel;
  std::vector<GiNaC::ex> jac;        // 3 x n_all, d pos / d q_j
  std::vector<GiNaC::ex> dvel_dq;    // 3 x n_free, d vel / d q_j
  std::vector<GiNaC::ex> stiffness;  // n_all x n_free, d (jac^T F)_i / d q_j
};

struct Derived {
  int n_free = 0, n_imposed = 0;
  std::vector<BodyKinematics> bodies;
  std::vector<GiNaC::ex> residual;                // n_all
  std::vector<GiNaC::ex> dr_dq, dr_dqd, dr_dqdd;  // n_free x n_free, column-major
  std::vector<GiNaC::ex> imposed_q, imposed_qd, imposed_qdd;  // n_imposed, functions of t
  std::vector<PointExprs> points;
  // T = sum_b 1/2 m v_G.v_G + 1/2 w_b.I_b w_b with the body-frame angular velocity w_b taken from
  // R^T dR/dt (not from the per-rotation accumulation the residual uses); V = sum_b m g z_G.
  GiNaC::ex kinetic = 0, potential = 0;
  GiNaC::realsymbol F[3] = {GiNaC::realsymbol("F0"), GiNaC::realsymbol("F1"), GiNaC::realsymbol("F2")};
};

/// Total time derivative d e / dt = sum_j (de/dq_j qd_j + de/dqd_j qdd_j) + de/dt.
GiNaC::ex time_derivative(const ModelData& m, const GiNaC::ex& e);

Derived derive(const ModelData& m);

}  // namespace roadvib::codegen
