// The C-PML of the spectral-element box (see the header): the damping profile per axis, the memory variables'
// update and the layer's forces, element by element in the box's 8 colours, then node by node.
#include "roadvib/sem/perfectly_matched_layer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "brick_kernel.hpp"
#include "roadvib/sem/elastic_box.hpp"
#include "roadvib/sem/run_checkpoint.hpp"

namespace roadvib::sem {

namespace {

/// The layer's element work of one order: the brick kernel's gradient and transposed products.
template <int N>
struct PmlLoop {
  using K = detail::BrickKernel<N>;
  static constexpr int P = K::P, Q = K::Q;
  K kern;
  explicit PmlLoop(const Gll& gll) { kern.set_tables(gll); }
};

/// One trapezoidal filter step (see the header): chi <- e chi + dt g; returns F[g] = chi - dt g / 2.
[[gnu::always_inline]] inline double filter(double& chi, double e, double dt, double g) {
  chi = e * chi + dt * g;
  return chi - 0.5 * dt * g;
}

/// The memory part dF of the stretched stress at one point of a face element, whose one stretched axis m has
/// d_m / kappa_m = dm, kappa_m = km and the 1 / s_m filter's decay eb: d_i = 0 and kappa_i = 1 on the other
/// axes, so the general point's terms they multiply vanish and F[G] is needed of the columns j != m only. The
/// same sums as general_memory_stress without its zero terms. x: the point's memory variables (advanced).
[[gnu::always_inline]] inline void face_memory_stress(const double (&G)[3][3], double dm, double km, double eb, int m,
                                                      double la, double mu_q, double ea, double dt, double* x,
                                                      double (&dF)[3][3]) {
  double F1[3][3] = {}, dc[3][3];
  for (int j = 0; j < 3; ++j) {
    if (j == m) continue;
    for (int k = 0; k < 3; ++k) {
      F1[k][j] = filter(x[3 * k + j], ea, dt, G[k][j]);
      dc[j][k] = km * (G[k][j] + dm * F1[k][j]) - G[k][j];  // c_jj = s_m for j != m
    }
  }
  const double inv = 1 / km;
  for (int k = 0; k < 3; ++k)  // c_mm = 1 / s_m
    dc[m][k] = inv * (G[k][m] - dm * filter(x[9 + k], eb, dt, G[k][m])) - G[k][m];
  // (s_m - 1)[G], the c_ik of the pairs (i, k) whose third axis is m; zero for the other pairs.
  const auto ds = [&](int k, int l) { return (km - 1) * G[k][l] + km * dm * F1[k][l]; };
  const int a = (m + 1) % 3, b = (m + 2) % 3;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) dF[i][j] = mu_q * (dc[j][i] + (i == j ? dc[j][j] : 3 - i - j == m ? ds(j, i) : 0.0));
  dF[m][m] += la * dc[m][m];
  dF[a][a] += la * (dc[a][a] + ds(b, b));
  dF[b][b] += la * (dc[b][b] + ds(a, a));
}

/// The memory part dF of the stretched stress at one point with any stretched axes (d_i / kappa_i = d[i],
/// kappa_i = kap[i], the 1 / s_i filters' decays eb[i] where slot[i] >= 0); two: two or more stretched axes, so
/// F^2[G] is kept too. x: the point's memory variables (advanced).
[[gnu::always_inline]] inline void general_memory_stress(const double (&G)[3][3], const double (&d)[3],
                                                         const double (&kap)[3], const double (&eb)[3],
                                                         const std::array<std::int8_t, 3>& slot, bool two, double la,
                                                         double mu_q, double ea, double dt, double* x,
                                                         double (&dF)[3][3]) {
  // F[G] and F^2[G] (F applied to F[G]).
  double F1[3][3], F2[3][3] = {};
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) F1[k][l] = filter(x[3 * k + l], ea, dt, G[k][l]);
  if (two)
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) F2[k][l] = filter(x[9 + 3 * k + l], ea, dt, F1[k][l]);
  double* xb = x + (two ? 18 : 9);
  // dc[j][k] = (c_jj - 1)[G[k][j]]: (s_a s_b - 1)[G] = (d_a + d_b) F[G] + d_a d_b F^2[G], then 1 / s_j on
  // y = s_a s_b [G]: y - d_j F_(alpha + d_j)[y].
  double dc[3][3];
  for (int j = 0; j < 3; ++j) {
    const int a = (j + 1) % 3, b = (j + 2) % 3;
    const double sum = d[a] + d[b], prod = d[a] * d[b], scale = kap[a] * kap[b] / kap[j];
    for (int k = 0; k < 3; ++k) dc[j][k] = sum * F1[k][j] + prod * F2[k][j];
    const int sj = slot[std::size_t(j)];
    if (sj >= 0) {
      double* xj = xb + 3 * sj;
      for (int k = 0; k < 3; ++k) {
        const double y = G[k][j] + dc[j][k];
        dc[j][k] -= d[j] * filter(xj[k], eb[j], dt, y);
      }
    }
    for (int k = 0; k < 3; ++k) dc[j][k] = scale * (G[k][j] + dc[j][k]) - G[k][j];
  }
  // (s_m - 1)[G] = (kappa_m - 1) G + kappa_m d_m F[G].
  const auto ds = [&](int mm, int k, int l) { return (kap[mm] - 1) * G[k][l] + kap[mm] * d[mm] * F1[k][l]; };
  // F_ij = lam delta_ij sum_k c_ik[G_kk] + mu (c_jj[G_ij] + c_ji[G_ji]), c_ik = s_m for i != k (m the third
  // axis): its memory part dF, with (s_m - 1)[G] = d_m F[G].
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) dF[i][j] = mu_q * (dc[j][i] + (i == j ? dc[j][j] : ds(3 - i - j, j, i)));
  for (int i = 0; i < 3; ++i) {
    double tr = 0;
    for (int k = 0; k < 3; ++k) tr += k == i ? dc[i][i] : ds(3 - i - k, k, k);
    dF[i][i] += la * tr;
  }
}

template <int N>
void pml_element_forces(const PmlLoop<N>& loop, const ElasticBox& box, const PerfectlyMatchedLayer::Element& el,
                        const std::array<std::vector<double>, 3>& d_axis, const std::array<std::vector<double>, 3>& k_axis,
                        PerfectlyMatchedLayer::State& st,
                        const double* u, const double* v, double* f) {
  using K = detail::BrickKernel<N>;
  constexpr int P = K::P, Q = K::Q;
  const BoxGrid& g = box.grid();
  const std::size_t e = el.e, ex = e % g.nex(), ey = (e / g.nex()) % g.ney(), ez = e / (g.nex() * g.ney());
  const double beta = v ? box.regions()[box.region_of(e)].beta_s : 0.0;
  double ue[3][Q], fe[3][Q], gx[3][Q], gy[3][Q], gz[3][Q], tx[3][Q], ty[3][Q], tz[3][Q];
  const std::size_t x0 = ex * N, y0 = ey * N, z0 = ez * N;
  K::gather(g.nxn(), g.nyn(), x0, y0, z0, u, v, beta, ue);
  const double hx = g.x_m[ex + 1] - g.x_m[ex], hy = g.y_m[ey + 1] - g.y_m[ey], hz = g.z_m[ez + 1] - g.z_m[ez];
  const double sx = 2 / hx, sy = 2 / hy, sz = 2 / hz, detJ = hx * hy * hz / 8;
  loop.kern.gradient(ue, gx, gy, gz, sx, sy, sz);
  std::array<double, P> lam, mu;
  for (int k = 0; k < P; ++k) {
    const auto& m = box.regions()[box.level_region(e, k)];
    lam[std::size_t(k)] = m.lambda_Pa(), mu[std::size_t(k)] = m.mu_Pa();
  }
  const double dt = st.dt_s, ea = st.decay_alpha;
  const std::size_t stride = PerfectlyMatchedLayer::point_values(el.axes), idx0[3] = {x0, y0, z0};
  // The stretched axis of a face element (one stretched axis), -1 otherwise.
  const int face_axis = el.axes != 1 ? -1 : el.slot[0] == 0 ? 0 : el.slot[1] == 0 ? 1 : 2;
  const bool two = el.axes >= 2;
  for (int q = 0; q < Q; ++q) {
    const int qi[3] = {q % P, (q / P) % P, q / (P * P)};
    double G[3][3];
    for (int c = 0; c < 3; ++c) G[c][0] = gx[c][q], G[c][1] = gy[c][q], G[c][2] = gz[c][q];
    double* x = st.chi_gradient.data() + el.offset + std::size_t(q) * stride;
    const double la = lam[std::size_t(qi[2])], mu_q = mu[std::size_t(qi[2])];
    double dF[3][3];
    if (face_axis >= 0) {
      const int m = face_axis;
      const std::size_t im = idx0[m] + std::size_t(qi[m]);
      face_memory_stress(G, d_axis[std::size_t(m)][im], k_axis[std::size_t(m)][im], st.decay_beta[std::size_t(m)][im], m,
                         la, mu_q, ea, dt, x, dF);
    } else {
      double d[3], kap[3], eb[3];  // d_i / kappa_i, kappa_i and the 1 / s_i filter's decay
      for (int i = 0; i < 3; ++i) {
        const std::size_t ix = idx0[i] + std::size_t(qi[i]);
        d[i] = d_axis[std::size_t(i)][ix], kap[i] = k_axis[std::size_t(i)][ix];
        eb[i] = el.slot[std::size_t(i)] >= 0 ? st.decay_beta[std::size_t(i)][ix] : 0.0;
      }
      general_memory_stress(G, d, kap, eb, el.slot, two, la, mu_q, ea, dt, x, dF);
    }
    const double W = loop.kern.w3[q] * detJ;
    for (int k = 0; k < 3; ++k) tx[k][q] = W * sx * dF[k][0], ty[k][q] = W * sy * dF[k][1], tz[k][q] = W * sz * dF[k][2];
  }
  loop.kern.divergence(tx, ty, tz, fe);
  K::scatter_subtract(g.nxn(), g.nyn(), x0, y0, z0, fe, f);
}

template <class Fn>
void with_pml_order(const ElasticBox& b, Fn&& fn) {
  detail::with_order<PmlLoop>(b.grid().order, "PerfectlyMatchedLayer", std::forward<Fn>(fn), b.gll());
}

}  // namespace

PerfectlyMatchedLayer::PerfectlyMatchedLayer(const ElasticBox& box, const PmlSettings& s) : settings_(s) {
  const BoxGrid& g = box.grid();
  const double L = s.thickness_m;
  if (!(L > 0) || !(s.round_trip_amplitude > 0 && s.round_trip_amplitude < 1) || s.power < 0 || !(s.alpha_per_s > 0) ||
      !(s.kappa_max >= 1) || !(s.speed_m_s >= 0))
    throw std::invalid_argument("PerfectlyMatchedLayer: needs a thickness > 0, 0 < R < 1, power >= 0, alpha > 0, kappa >= 1, speed >= 0");
  if (!absorbing_layer_fits(g, L)) throw std::invalid_argument("PerfectlyMatchedLayer: the layer is as thick as the box");
  const std::vector<double>* edges[3] = {&g.x_m, &g.y_m, &g.z_m};
  double cp = s.speed_m_s;
  if (!(cp > 0))
    for (const auto& m : box.regions()) cp = std::max(cp, m.cp_m_s());
  d0_ = (s.power + 1) * cp * std::log(1 / s.round_trip_amplitude) / (2 * L);
  // d_i per node coordinate along each axis (the depth into the layer from the nearer absorbing face).
  const Gll& gll = box.gll();
  for (int axis = 0; axis < 3; ++axis) {
    const auto& e = *edges[axis];
    const auto xs = node_coordinates(e, gll);
    auto& d = d_axis_[std::size_t(axis)];
    d.assign(xs.size(), 0.0);
    k_axis_[std::size_t(axis)].assign(xs.size(), 1.0);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      double xi = 0;
      if (g.faces[std::size_t(2 * axis)] == Face::absorbing) xi = std::max(xi, L - (xs[i] - e.front()));
      if (axis < 2 && g.faces[std::size_t(2 * axis + 1)] == Face::absorbing) xi = std::max(xi, L - (e.back() - xs[i]));
      xi = std::min(xi, L);
      const double shape = xi > 1e-12 * L ? std::pow(xi / L, s.power) : 0.0;
      k_axis_[std::size_t(axis)][i] = 1 + (s.kappa_max - 1) * shape;
      d[i] = d0_ * shape / k_axis_[std::size_t(axis)][i];  // s = kappa (1 + (d / kappa) / p)
    }
  }
  // Elements with a stretched axis anywhere in them.
  element_in_layer_.assign(g.n_elements(), 0);
  const std::size_t n = std::size_t(g.order), P = n + 1;
  std::size_t offset = 0;
  for (std::size_t ez = 0; ez < g.nez(); ++ez)
    for (std::size_t ey = 0; ey < g.ney(); ++ey)
      for (std::size_t ex = 0; ex < g.nex(); ++ex) {
        const std::size_t e = g.element(ex, ey, ez);
        if (box.is_void(e)) continue;
        Element el{std::uint32_t(e), 0, {-1, -1, -1}, offset};
        const std::size_t first[3] = {ex * n, ey * n, ez * n};
        for (int axis = 0; axis < 3; ++axis) {
          bool on = false;
          for (std::size_t a = 0; a <= n; ++a) on = on || d_axis_[std::size_t(axis)][first[axis] + a] > 0;
          if (on) el.slot[std::size_t(axis)] = std::int8_t(el.axes++);
        }
        if (el.axes == 0) continue;
        element_in_layer_[e] = 1;
        by_colour_[((ex + box.colour_x_offset()) & 1) | ((ey & 1) << 1) | ((ez & 1) << 2)].push_back(
            std::uint32_t(elements_.size()));
        elements_.push_back(el);
        offset += P * P * P * point_values(el.axes);
      }
  n_gradient_values_ = offset;
  // Nodes: e1 = sum d_i, e2 = sum_{i<j} d_i d_j, e3 = d_x d_y d_z of S (times the node's mass).
  damping_.assign(box.n_dofs(), 0.0);
  mass_scale_.assign(g.n_nodes(), 1.0);
  const auto& mass = box.node_mass_kg();
  std::size_t node_offset = 0;
  for (std::size_t iz = 0; iz < g.nzn(); ++iz)
    for (std::size_t iy = 0; iy < g.nyn(); ++iy)
      for (std::size_t ix = 0; ix < g.nxn(); ++ix) {
        const std::size_t nd = g.node(ix, iy, iz);
        const double dx = d_axis_[0][ix], dy = d_axis_[1][iy], dz = d_axis_[2][iz];
        const int axes = (dx > 0) + (dy > 0) + (dz > 0);
        if (mass[nd] == 0 || axes == 0) continue;
        const double ks = k_axis_[0][ix] * k_axis_[1][iy] * k_axis_[2][iz];
        mass_scale_[nd] = ks;
        const double M = ks * mass[nd];
        const double e1m = M * (dx + dy + dz);
        nodes_.push_back({std::uint32_t(nd), std::uint8_t(axes), node_offset, e1m, M * (dx * dy + dx * dz + dy * dz),
                          M * dx * dy * dz});
        for (int c = 0; c < 3; ++c) damping_[ElasticBox::dof(nd, c)] = e1m;
        node_offset += 3 * std::size_t(axes);
      }
  n_node_values_ = node_offset;
}

PerfectlyMatchedLayer::State PerfectlyMatchedLayer::initial_state(double dt) const {
  State st;
  st.dt_s = dt;
  st.chi_gradient.assign(n_gradient_values_, 0.0);
  st.chi_node.assign(n_node_values_, 0.0);
  const double a = settings_.alpha_per_s;
  st.decay_alpha = std::exp(-a * dt);
  st.gain_alpha = dt * (1 / (1 - st.decay_alpha) - 0.5);  // steady F[g] / g of the trapezoidal filter
  for (int axis = 0; axis < 3; ++axis) {
    const auto& d = d_axis_[std::size_t(axis)];
    auto& e = st.decay_beta[std::size_t(axis)];
    e.resize(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) e[i] = std::exp(-(a + d[i]) * dt);
  }
  return st;
}

void PerfectlyMatchedLayer::add_forces(const ElasticBox& box, const double* u, const double* v, State& st,
                                       double* f) const {
  // Stiffness side, by colour (parity of the element indices) so that threads never write the same node, in
  // one parallel region; an element's work grows with its stretched axes, so the threads take them in small
  // chunks as they come free.
  with_pml_order(box, [&](const auto& loop) {
    constexpr int N = std::remove_cvref_t<decltype(loop)>::K::P - 1;
#pragma omp parallel if (elements_.size() >= 16)
    for (const auto& list : by_colour_) {
      const long ne = long(list.size());
#pragma omp for schedule(dynamic, 4)
      for (long i = 0; i < ne; ++i) pml_element_forces<N>(loop, box, elements_[list[std::size_t(i)]], d_axis_, k_axis_, st, u, v, f);
    }
  });
  // Mass side (the header's expansion of (i omega)^2 S, its damping e1 M in the dashpots):
  //   f -= e1 M alpha^2 (F u - q u) + e2 M (u - 2 alpha F u + alpha^2 F^2 u) + e3 M (F u - 2 alpha F^2 u + alpha^2 F^3 u).
  const double dt = st.dt_s, ea = st.decay_alpha, a = settings_.alpha_per_s, a2 = a * a, qa = st.gain_alpha;
  const long nn = long(nodes_.size());
#pragma omp parallel for schedule(static) if (nn >= 4096)
  for (long i = 0; i < nn; ++i) {
    const Node& nd = nodes_[std::size_t(i)];
    double* x = st.chi_node.data() + nd.offset;
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = ElasticBox::dof(nd.node, c);
      const double uk = u[k];
      const double F1 = filter(x[c], ea, dt, uk);
      const double F2 = nd.axes >= 2 ? filter(x[3 + c], ea, dt, F1) : 0.0;
      const double F3 = nd.axes >= 3 ? filter(x[6 + c], ea, dt, F2) : 0.0;
      f[k] -= nd.e1m * a2 * (F1 - qa * uk) + nd.e2m * (uk - 2 * a * F1 + a2 * F2) + nd.e3m * (F1 - 2 * a * F2 + a2 * F3);
    }
  }
}

void PerfectlyMatchedLayer::write_state(const State& s, CheckpointWriter& w) {
  w.put(std::span<const double>(s.chi_gradient)), w.put(std::span<const double>(s.chi_node));
}

void PerfectlyMatchedLayer::read_state(State& s, CheckpointReader& r) {
  r.get_into(s.chi_gradient), r.get_into(s.chi_node);
}

}  // namespace roadvib::sem
