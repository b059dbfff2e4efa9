// Symbolic derivation (derive.hpp). Formulas: EasyDyn (Verlinden, Ben Fekih and Kouroussis, Theor. Appl.
// Mech. Lett. 3 (2013); the EasyDyn manual, Verlinden, Kouroussis, Conti): kinematics composed along the
// transformation chain, angular velocity accumulated as R_before * axis * d(angle)/dt for every elementary
// rotation (exact, no trigonometric simplification needed), residual by the virtual power principle
//   r_j = sum_b (d v_G/d qd_j) . (m a_G - m g) + (d omega/d qd_j) . (I_G alpha + omega x I_G omega),
// I_G = R I R^T the inertia at the centre of mass in the ground frame.
// The energies follow a separate path: T = sum 1/2 m v_G.v_G + 1/2 w_b.I w_b, with the body-frame angular
// velocity w_b = vee(R^T dR/dt) (Poisson's kinematic equation dR/dt = R [w_b]x), V = sum m g z_G; for
// holonomic coordinates Lagrange's equations d/dt(dT/dqd_j) - dT/dq_j + dV/dq_j give the same r_j
// (Goldstein, Classical Mechanics, sec. 1.4), which the tests check numerically.
#include "roadvib/codegen/derive.hpp"

namespace roadvib::codegen {
namespace {

using GiNaC::ex;

Mat3 identity() { return {1, 0, 0, 0, 1, 0, 0, 0, 1}; }

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 c;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) {
      ex s = 0;
      for (int k = 0; k < 3; ++k) s += a[r + 3 * k] * b[k + 3 * col];
      c[r + 3 * col] = s;
    }
  return c;
}

Vec3 mul(const Mat3& a, const Vec3& v) {
  Vec3 w;
  for (int r = 0; r < 3; ++r) w[r] = a[r] * v[0] + a[r + 3] * v[1] + a[r + 6] * v[2];
  return w;
}

Mat3 transpose(const Mat3& a) {
  Mat3 t;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t[c + 3 * r] = a[r + 3 * c];
  return t;
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Elementary rotation matrices (right-handed, active): e.g. rot_y maps z onto (sin, 0, cos).
Mat3 rotation(Transform::Kind k, const ex& a) {
  const ex c = GiNaC::cos(a), s = GiNaC::sin(a);
  switch (k) {
    case Transform::Kind::rot_x: return {1, 0, 0, 0, c, s, 0, -s, c};
    case Transform::Kind::rot_y: return {c, 0, -s, 0, 1, 0, s, 0, c};
    case Transform::Kind::rot_z: return {c, s, 0, -s, c, 0, 0, 0, 1};
    default: return identity();
  }
}

Vec3 axis(Transform::Kind k) {
  switch (k) {
    case Transform::Kind::rot_x: return {1, 0, 0};
    case Transform::Kind::rot_y: return {0, 1, 0};
    default: return {0, 0, 1};
  }
}

Vec3 dt(const ModelData& m, const Vec3& v) {
  return {time_derivative(m, v[0]), time_derivative(m, v[1]), time_derivative(m, v[2])};
}

}  // namespace

ex time_derivative(const ModelData& m, const ex& e) {
  ex d = e.diff(m.t);
  for (int j = 0; j < m.n_all(); ++j) {
    const auto& c = m.coord(j);
    d += e.diff(c.q) * c.qd + e.diff(c.qd) * c.qdd;
  }
  return d;
}

Derived derive(const ModelData& m) {
  Derived d;
  d.n_free = m.n_free();
  d.n_imposed = m.n_imposed();
  const int nf = m.n_free(), na = m.n_all();

  // Body kinematics: compose the parent's frame with the body's elementary factors.
  struct Frame {
    Mat3 R;
    Vec3 p, omega;
  };
  std::vector<Frame> frames;
  for (const auto& b : m.bodies) {
    Frame f = b.parent < 0 ? Frame{identity(), {0, 0, 0}, {0, 0, 0}} : frames[b.parent];
    for (const auto& fac : b.transform.factors()) {
      if (fac.kind == Transform::Kind::translate) {
        const Vec3 t = mul(f.R, Vec3{fac.args[0], fac.args[1], fac.args[2]});
        for (int i = 0; i < 3; ++i) f.p[i] += t[i];
      } else {
        const Vec3 w = mul(f.R, axis(fac.kind));
        const ex rate = time_derivative(m, fac.args[0]);
        for (int i = 0; i < 3; ++i) f.omega[i] += w[i] * rate;
        f.R = mul(f.R, rotation(fac.kind, fac.args[0]));
      }
    }
    frames.push_back(f);
    BodyKinematics k;
    k.R = f.R;
    k.pos = f.p;
    k.vel = dt(m, k.pos);
    k.acc = dt(m, k.vel);
    k.omega = f.omega;
    k.alpha = dt(m, k.omega);
    d.bodies.push_back(k);
  }

  // Residual by the virtual power principle, gravity g along -z.
  const ex g = m.params.front().sym;
  d.residual.assign(na, 0);
  for (std::size_t ib = 0; ib < m.bodies.size(); ++ib) {
    const auto& b = m.bodies[ib];
    const auto& k = d.bodies[ib];
    const Mat3 Ib = {b.inertia.xx, b.inertia.xy, b.inertia.xz, b.inertia.xy, b.inertia.yy,
                     b.inertia.yz, b.inertia.xz, b.inertia.yz, b.inertia.zz};
    const Mat3 IG = mul(mul(k.R, Ib), transpose(k.R));
    const Vec3 force = {b.mass * k.acc[0], b.mass * k.acc[1], b.mass * (k.acc[2] + g)};
    const Vec3 Iw = mul(IG, k.omega), Ia = mul(IG, k.alpha), wIw = cross(k.omega, Iw);
    const Vec3 moment = {Ia[0] + wIw[0], Ia[1] + wIw[1], Ia[2] + wIw[2]};
    for (int j = 0; j < na; ++j) {
      const auto& qd = m.coord(j).qd;
      const Vec3 dv = {k.vel[0].diff(qd), k.vel[1].diff(qd), k.vel[2].diff(qd)};
      const Vec3 dw = {k.omega[0].diff(qd), k.omega[1].diff(qd), k.omega[2].diff(qd)};
      d.residual[j] += dot(dv, force) + dot(dw, moment);
    }
  }

  // Energies (see the top of this file).
  for (std::size_t ib = 0; ib < m.bodies.size(); ++ib) {
    const auto& b = m.bodies[ib];
    const auto& k = d.bodies[ib];
    Mat3 Rdot;
    for (int i = 0; i < 9; ++i) Rdot[i] = time_derivative(m, k.R[i]);
    const Mat3 W = mul(transpose(k.R), Rdot);  // [w_b]x, skew-symmetric: W(2,1) = w_x, W(0,2) = w_y, W(1,0) = w_z
    const Vec3 wb = {(W[2 + 3 * 1] - W[1 + 3 * 2]) / 2, (W[0 + 3 * 2] - W[2 + 3 * 0]) / 2,
                     (W[1 + 3 * 0] - W[0 + 3 * 1]) / 2};
    const Mat3 Ib = {b.inertia.xx, b.inertia.xy, b.inertia.xz, b.inertia.xy, b.inertia.yy,
                     b.inertia.yz, b.inertia.xz, b.inertia.yz, b.inertia.zz};
    d.kinetic += b.mass * dot(k.vel, k.vel) / 2 + dot(wb, mul(Ib, wb)) / 2;
    d.potential += b.mass * g * k.pos[2];
  }

  // Jacobians of the free rows with respect to the free q, qd, qdd (symbolic).
  d.dr_dq.resize(nf * nf);
  d.dr_dqd.resize(nf * nf);
  d.dr_dqdd.resize(nf * nf);
  for (int j = 0; j < nf; ++j)
    for (int i = 0; i < nf; ++i) {
      d.dr_dq[i + nf * j] = d.residual[i].diff(m.free[j].q);
      d.dr_dqd[i + nf * j] = d.residual[i].diff(m.free[j].qd);
      d.dr_dqdd[i + nf * j] = d.residual[i].diff(m.free[j].qdd);
    }

  // Imposed schedule: explicit functions of t.
  for (const auto& c : m.imposed) {
    d.imposed_q.push_back(c.expression);
    d.imposed_qd.push_back(c.expression.diff(m.t));
    d.imposed_qdd.push_back(c.expression.diff(m.t, 2));
  }

  // Points: position, velocity and their partial derivatives.
  for (const auto& p : m.points) {
    PointExprs e;
    const Frame& f = frames[p.body];
    const Vec3 r = mul(f.R, p.local);
    for (int i = 0; i < 3; ++i) e.pos[i] = f.p[i] + r[i];
    e.vel = dt(m, e.pos);
    e.jac.resize(3 * na);
    for (int j = 0; j < na; ++j)
      for (int i = 0; i < 3; ++i) e.jac[i + 3 * j] = e.pos[i].diff(m.coord(j).q);
    e.dvel_dq.resize(3 * nf);
    for (int j = 0; j < nf; ++j)
      for (int i = 0; i < 3; ++i) e.dvel_dq[i + 3 * j] = e.vel[i].diff(m.free[j].q);
    // Geometric stiffness of a constant ground-frame force F: d (jac^T F)_i / d q_j.
    e.stiffness.resize(na * nf);
    for (int i = 0; i < na; ++i) {
      const ex gi = e.jac[3 * i] * d.F[0] + e.jac[1 + 3 * i] * d.F[1] + e.jac[2 + 3 * i] * d.F[2];
      for (int j = 0; j < nf; ++j) e.stiffness[i + na * j] = gi.diff(m.free[j].q);
    }
    d.points.push_back(std::move(e));
  }
  return d;
}

}  // namespace roadvib::codegen
