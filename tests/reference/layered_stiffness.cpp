// Exact stiffness matrices of a layer and of a half-space for the axisymmetric P-SV problem (Kausel and
// Roesset 1981, BSSA 71(6); Kausel 2006, Fundamental Solutions in Elastodynamics, ch. 10), built from the
// plane-wave solutions of the layer, and their condensation to the surface.
//
// Ansatz (z DOWN = depth, r outward): u_r = U_r(z) J1(k r), u_z = U_z(z) J0(k r). The Navier equations
// (exp(+i w t)) reduce to ODEs in z whose solutions are U = A exp(s z) with
//   P waves: s = -+nu_p, A = (k, -s),   S waves: s = -+nu_s, A = (s, -k),
//   nu_p = sqrt(k^2 - w^2 / cp^2), nu_s = sqrt(k^2 - w^2 / cs^2), Re nu >= 0 (principal root),
// and the tractions on a horizontal plane, sigma_zz = S_z J0, sigma_rz = S_r J1, are
//   S_z = lambda k A_r + (lambda + 2 mu) s A_z,   S_r = mu (s A_r - k A_z).
// (Derivation: div u = (k U_r + U_z') J0, rot_theta u = (U_r' + k U_z) J1; the P solution has zero
// rotation, the S solution zero divergence.) In a layer 0 <= z <= h the down-going waves are normalised at
// the top, exp(-nu z), the up-going ones at the bottom, exp(nu (z - h)), so every entry holds exp(-nu h)
// with |exp(-nu h)| <= 1: no overflow for any k h (the normalised form of Kausel and Roesset).
// With D the displacements and P the external forces (-S at the top, normal -z; +S at the bottom, normal
// +z) of the four waves, the layer stiffness is K = P D^{-1}.
#include <cmath>

#include "layered_internal.hpp"

namespace roadvib::reference::detail {

namespace {

struct Wave {
  cplx s;       // exponent of exp(s z)
  cplx ar, az;  // displacement amplitudes (r, z)
  cplx sr, sz;  // traction amplitudes S_r, S_z
};

struct Numbers {
  cplx nu_p, nu_s;
  ComplexModuli m;
};

Numbers numbers(const SoilLayer& layer, double k, cplx omega) {
  Numbers n;
  n.m = complex_moduli(layer, omega);
  const cplx rw2 = layer.rho_kg_m3 * omega * omega;
  // k_p^2 = rho w^2 / (lambda + 2 mu), k_s^2 = rho w^2 / mu with the complex moduli.
  n.nu_p = std::sqrt(k * k - rw2 / (n.m.lambda + 2.0 * n.m.mu));
  n.nu_s = std::sqrt(k * k - rw2 / n.m.mu);
  return n;
}

Wave wave(const Numbers& n, double k, bool p_wave, bool down) {
  Wave w;
  w.s = down ? -(p_wave ? n.nu_p : n.nu_s) : (p_wave ? n.nu_p : n.nu_s);
  if (p_wave)
    w.ar = k, w.az = -w.s;
  else
    w.ar = w.s, w.az = -k;
  w.sz = n.m.lambda * k * w.ar + (n.m.lambda + 2.0 * n.m.mu) * w.s * w.az;
  w.sr = n.m.mu * (w.s * w.ar - k * w.az);
  return w;
}

}  // namespace

ComplexModuli complex_moduli(const SoilLayer& l, cplx omega) {
  const double mu = l.rho_kg_m3 * l.cs_m_s * l.cs_m_s;
  const double lambda = l.rho_kg_m3 * l.cp_m_s * l.cp_m_s - 2.0 * mu;
  const cplx f = 1.0 + cplx(0.0, 1.0) * omega * l.beta_s;
  return {lambda * f, mu * f};
}

Mat4c layer_stiffness(const SoilLayer& layer, double k, cplx omega) {
  const Numbers n = numbers(layer, k, omega);
  const double h = layer.thickness_m;
  const cplx ep = std::exp(-n.nu_p * h), es = std::exp(-n.nu_s * h);
  Mat4c D, P;
  // Columns: P down, S down, P up, S up; factor of each wave at the top and at the bottom.
  const Wave w[4] = {wave(n, k, true, true), wave(n, k, false, true), wave(n, k, true, false),
                     wave(n, k, false, false)};
  const cplx top[4] = {1.0, 1.0, ep, es}, bottom[4] = {ep, es, 1.0, 1.0};
  for (int j = 0; j < 4; ++j) {
    D(0, j) = w[j].ar * top[j], D(1, j) = w[j].az * top[j];
    D(2, j) = w[j].ar * bottom[j], D(3, j) = w[j].az * bottom[j];
    P(0, j) = -w[j].sr * top[j], P(1, j) = -w[j].sz * top[j];
    P(2, j) = w[j].sr * bottom[j], P(3, j) = w[j].sz * bottom[j];
  }
  // K = P D^{-1}  <=>  K^T = D^{-T} P^T.
  return D.transpose().partialPivLu().solve(P.transpose()).transpose();
}

Mat2c halfspace_stiffness(const SoilLayer& layer, double k, cplx omega) {
  const Numbers n = numbers(layer, k, omega);
  const Wave w[2] = {wave(n, k, true, true), wave(n, k, false, true)};
  Mat2c D, P;
  for (int j = 0; j < 2; ++j) {
    D(0, j) = w[j].ar, D(1, j) = w[j].az;
    P(0, j) = -w[j].sr, P(1, j) = -w[j].sz;
  }
  return P * D.inverse();
}

Mat2c surface_stiffness(const LayeredHalfSpace& model, double k, cplx omega) {
  const auto& L = model.layers;
  Mat2c K = halfspace_stiffness(L.back(), k, omega);
  // Static condensation of the interface below each layer: K_top = K_tt - K_tb (K_bb + K)^{-1} K_bt.
  for (std::size_t i = L.size() - 1; i-- > 0;) {
    const Mat4c Kl = layer_stiffness(L[i], k, omega);
    const Mat2c Kbb = Kl.block<2, 2>(2, 2) + K;
    K = Kl.block<2, 2>(0, 0) - Kl.block<2, 2>(0, 2) * Kbb.partialPivLu().solve(Kl.block<2, 2>(2, 0));
  }
  return K;
}

std::array<cplx, 2> static_asymptote(const SoilLayer& top, cplx omega) {
  // Boussinesq: surface u_z = P (1 - nu) / (2 pi mu r), u_r = -P (1 - 2 nu) / (4 pi mu r) (towards the
  // load; Johnson 1985, Contact Mechanics, eq. 3.17); with int_0^inf J_n(k r) dk = 1 / r (n = 0, 1) and
  // the (1/2 pi) of the Hankel pair, k F_zz -> (1 - nu) / mu, k F_rz -> -(1 - 2 nu) / (2 mu). Both Lame
  // constants carry the same factor (1 + i w beta), so nu stays real.
  const ComplexModuli m = complex_moduli(top, omega);
  const double cs2 = top.cs_m_s * top.cs_m_s, cp2 = top.cp_m_s * top.cp_m_s;
  const double nu = (cp2 - 2.0 * cs2) / (2.0 * (cp2 - cs2));
  return {(1.0 - nu) / m.mu, -(1.0 - 2.0 * nu) / (2.0 * m.mu)};
}

}  // namespace roadvib::reference::detail
