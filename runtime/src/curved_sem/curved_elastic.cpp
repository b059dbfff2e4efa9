// Curved spectral elements: the GLL points of the 27-node elements, their geometric factors, the lumped mass,
// the sphere's dashpots, the symmetry planes and the matrix-free element forces (curved_elastic.hpp).
#include "roadvib/curved_sem/curved_elastic.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "roadvib/common/point_index.hpp"

namespace roadvib::curved_sem {

namespace {

using M3 = std::array<std::array<double, 3>, 3>;

double det3(const M3& J) {
  return J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
         J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
}

M3 inverse3(const M3& J, double det) {
  M3 I;
  I[0][0] = (J[1][1] * J[2][2] - J[1][2] * J[2][1]) / det;
  I[0][1] = (J[0][2] * J[2][1] - J[0][1] * J[2][2]) / det;
  I[0][2] = (J[0][1] * J[1][2] - J[0][2] * J[1][1]) / det;
  I[1][0] = (J[1][2] * J[2][0] - J[1][0] * J[2][2]) / det;
  I[1][1] = (J[0][0] * J[2][2] - J[0][2] * J[2][0]) / det;
  I[1][2] = (J[0][2] * J[1][0] - J[0][0] * J[1][2]) / det;
  I[2][0] = (J[1][0] * J[2][1] - J[1][1] * J[2][0]) / det;
  I[2][1] = (J[0][1] * J[2][0] - J[0][0] * J[2][1]) / det;
  I[2][2] = (J[0][0] * J[1][1] - J[0][1] * J[1][0]) / det;
  return I;
}

constexpr std::size_t kGeom = 11;  // per point: dxi_alpha/dx_j (alpha-major), lambda w |J|, mu w |J|

/// p moved by 1e-6 of its distance towards `centre`: a point on an element face that is a layer interface then
/// takes the material of this element's side.
std::array<double, 3> towards(const std::array<double, 3>& p, const std::array<double, 3>& centre) {
  return {p[0] + 1e-6 * (centre[0] - p[0]), p[1] + 1e-6 * (centre[1] - p[1]), p[2] + 1e-6 * (centre[2] - p[2])};
}

}  // namespace

void quadratic_map(const mesh::HexHemisphere& m, std::size_t element, const std::array<double, 3>& xi,
                   std::array<double, 3>& x, std::array<std::array<double, 3>, 3>& J) {
  // Lagrange basis of the points -1, 0, 1 and its derivative, per axis.
  double L[3][3], dL[3][3];
  for (int d = 0; d < 3; ++d) {
    const double s = xi[std::size_t(d)];
    L[d][0] = 0.5 * s * (s - 1), L[d][1] = 1 - s * s, L[d][2] = 0.5 * s * (s + 1);
    dL[d][0] = s - 0.5, dL[d][1] = -2 * s, dL[d][2] = s + 0.5;
  }
  x = {0, 0, 0};
  J = {};
  const auto& h = m.elements[element];
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const auto& p = m.nodes[h[std::size_t(i + 3 * j + 9 * k)]];
        const double w = L[0][i] * L[1][j] * L[2][k];
        const double g[3] = {dL[0][i] * L[1][j] * L[2][k], L[0][i] * dL[1][j] * L[2][k], L[0][i] * L[1][j] * dL[2][k]};
        for (int r = 0; r < 3; ++r) {
          x[std::size_t(r)] += w * p[std::size_t(r)];
          for (int c = 0; c < 3; ++c) J[std::size_t(r)][std::size_t(c)] += g[c] * p[std::size_t(r)];
        }
      }
}

GllMesh gll_mesh(const mesh::HexHemisphere& m, int order) {
  if (order < 1 || order > 8) throw std::invalid_argument(fmt::format("spectral-element order must be 1..8, got {}", order));
  GllMesh g;
  g.order = order;
  g.gll = sem::make_gll(order);
  g.n_elements = m.elements.size();
  const std::size_t n = std::size_t(order) + 1;
  g.element_nodes.resize(g.n_elements * n * n * n);
  PointIndex index(1e-9 * m.spec.radius_m);
  std::array<double, 3> x;
  M3 J;
  for (std::size_t e = 0; e < g.n_elements; ++e)
    for (std::size_t c = 0; c < n; ++c)
      for (std::size_t b = 0; b < n; ++b)
        for (std::size_t a = 0; a < n; ++a) {
          quadratic_map(m, e, {g.gll.x[a], g.gll.x[b], g.gll.x[c]}, x, J);
          g.element_nodes[e * n * n * n + a + n * (b + n * c)] = index.insert(x);
        }
  g.nodes = index.points();
  return g;
}

CurvedElastic::CurvedElastic(const mesh::HexHemisphere& m, int order, std::vector<fem::Material> regions,
                             const std::function<std::uint16_t(const std::array<double, 3>&)>& region_at, bool dashpots)
    : mesh_(gll_mesh(m, order)), radius_m_(m.spec.radius_m) {
  const std::size_t n = std::size_t(order) + 1, n3 = n * n * n, ne = mesh_.n_elements;
  const auto& gl = mesh_.gll;
  geom_.resize(ne * n3 * kGeom);
  beta_.resize(ne);
  mass_.assign(mesh_.nodes.size(), 0.0);
  node_cs_.assign(mesh_.nodes.size(), 0.0);
  const auto material = [&](const std::array<double, 3>& x) -> const fem::Material& {
    const std::uint16_t r = region_at(x);
    if (r >= regions.size()) throw std::invalid_argument("curved spectral elements: a point has no region");
    return regions[r];
  };
  std::array<double, 3> x;
  M3 J;
  min_edge_ = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < ne; ++e) {
    quadratic_map(m, e, {0, 0, 0}, x, J);
    const std::array<double, 3> centre = x;
    beta_[e] = material(x).beta_s;
    beta_max_ = std::max(beta_max_, beta_[e]);
    double sign = 0;
    for (std::size_t c = 0; c < n; ++c)
      for (std::size_t b = 0; b < n; ++b)
        for (std::size_t a = 0; a < n; ++a) {
          const std::size_t q = a + n * (b + n * c);
          quadratic_map(m, e, {gl.x[a], gl.x[b], gl.x[c]}, x, J);
          const double det = det3(J);
          if (sign == 0) sign = det > 0 ? 1 : -1;
          if (!(det * sign > 0))
            throw std::invalid_argument(fmt::format("curved spectral elements: element {} is inverted or degenerate at a "
                                                    "GLL point (det J = {:g})", e, det));
          const M3 I = inverse3(J, det);
          const double jw = std::abs(det) * gl.w[a] * gl.w[b] * gl.w[c];
          const auto& mat = material(towards(x, centre));
          double* g = geom_.data() + (e * n3 + q) * kGeom;
          for (int al = 0; al < 3; ++al)
            for (int j = 0; j < 3; ++j) g[3 * al + j] = I[std::size_t(al)][std::size_t(j)];
          g[9] = mat.lambda_Pa() * jw, g[10] = mat.mu_Pa() * jw;
          mass_[mesh_.element(e)[q]] += mat.rho_kg_m3 * jw;
          node_cs_[mesh_.element(e)[q]] = mat.cs_m_s();
        }
    // Edge lengths between the corners (27-node corners at i, j, k in {0, 2}).
    const auto& h = m.elements[e];
    const auto corner = [&](int i, int j, int k) { return m.nodes[h[std::size_t(2 * i + 6 * j + 18 * k)]]; };
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 4; ++s) {
        int c0[3] = {0, 0, 0};
        c0[(d + 1) % 3] = s & 1, c0[(d + 2) % 3] = s >> 1;
        int c1[3] = {c0[0], c0[1], c0[2]};
        c1[d] = 1;
        const auto p = corner(c0[0], c0[1], c0[2]), q = corner(c1[0], c1[1], c1[2]);
        const double len = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
        min_edge_ = std::min(min_edge_, len), max_edge_ = std::max(max_edge_, len);
      }
  }
  // Symmetry planes of a quarter model: u_x = 0 on x = 0, u_y = 0 on y = 0.
  fixed_.assign(n_dofs(), 0);
  if (m.spec.quarter) {
    const double tol = 1e-9 * m.spec.radius_m;
    for (std::size_t i = 0; i < mesh_.nodes.size(); ++i) {
      if (std::abs(mesh_.nodes[i][0]) < tol) fixed_[3 * i] = 1;
      if (std::abs(mesh_.nodes[i][1]) < tol) fixed_[3 * i + 1] = 1;
    }
  }
  // Dashpots on the faces zeta = +1 of the elements on the sphere: area weight w_a w_b |x_xi x x_eta|.
  std::unordered_map<std::uint32_t, std::size_t> slot;
  for (std::size_t e = 0; e < ne; ++e) {
    if (!dashpots || !m.on_sphere[e]) continue;
    std::array<double, 3> centre;
    quadratic_map(m, e, {0, 0, 0}, centre, J);
    for (std::size_t b = 0; b < n; ++b)
      for (std::size_t a = 0; a < n; ++a) {
        quadratic_map(m, e, {gl.x[a], gl.x[b], 1.0}, x, J);
        const double t1[3] = {J[0][0], J[1][0], J[2][0]}, t2[3] = {J[0][1], J[1][1], J[2][1]};
        double nv[3] = {t1[1] * t2[2] - t1[2] * t2[1], t1[2] * t2[0] - t1[0] * t2[2], t1[0] * t2[1] - t1[1] * t2[0]};
        const double len = std::hypot(nv[0], nv[1], nv[2]);
        for (double& c : nv) c /= len;
        const double area = len * gl.w[a] * gl.w[b];
        const auto& mat = material(towards(x, centre));
        const double cp = mat.rho_kg_m3 * mat.cp_m_s() * area, cs = mat.rho_kg_m3 * mat.cs_m_s() * area;
        const std::uint32_t node = mesh_.element(e)[a + n * (b + n * (n - 1))];
        auto [it, fresh] = slot.try_emplace(node, dashpot_.size());
        if (fresh) dashpot_node_.push_back(node), dashpot_.push_back({}), sphere_ga_.push_back({});
        auto& d = dashpot_[it->second];
        auto& ga = sphere_ga_[it->second];
        // rho (cp n n^T + cs (I - n n^T)) = rho cs I + rho (cp - cs) n n^T
        const int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
        const double gA = mat.mu_Pa() * area;
        ga[0] += gA;
        for (int k = 0; k < 6; ++k) {
          d[std::size_t(k)] += (ij[k][0] == ij[k][1] ? cs : 0.0) + (cp - cs) * nv[ij[k][0]] * nv[ij[k][1]];
          ga[std::size_t(k + 1)] += gA * nv[ij[k][0]] * nv[ij[k][1]];
        }
      }
  }
  // Greedy colouring over shared corners (conforming hexahedra that share any point share a corner).
  std::vector<std::vector<std::uint32_t>> corner_elements(m.nodes.size());
  const int corners[8] = {0, 2, 6, 8, 18, 20, 24, 26};
  for (std::size_t e = 0; e < ne; ++e)
    for (int c : corners) corner_elements[m.elements[e][std::size_t(c)]].push_back(std::uint32_t(e));
  std::vector<int> colour(ne, -1);
  for (std::size_t e = 0; e < ne; ++e) {
    std::uint64_t used = 0;
    for (int c : corners)
      for (auto o : corner_elements[m.elements[e][std::size_t(c)]])
        if (colour[o] >= 0) used |= 1ULL << colour[o];
    int k = 0;
    while (used & (1ULL << k)) ++k;
    if (k >= 64) throw std::logic_error("curved spectral elements: more than 64 colours");
    colour[e] = k;
    if (std::size_t(k) >= colours_.size()) colours_.resize(std::size_t(k) + 1);
    colours_[std::size_t(k)].push_back(std::uint32_t(e));
  }
}

void CurvedElastic::set_boundary_springs(double alpha_n, double alpha_t) {
  spring_.assign(sphere_ga_.size(), {});
  for (std::size_t k = 0; k < sphere_ga_.size(); ++k) {
    const auto& ga = sphere_ga_[k];
    for (int c = 0; c < 6; ++c)
      spring_[k][std::size_t(c)] = ((c < 3 ? alpha_t * ga[0] : 0.0) + (alpha_n - alpha_t) * ga[std::size_t(c + 1)]) / radius_m_;
  }
}

void CurvedElastic::add_absorbing_layer(const sem::AbsorbingLayer& layer) {
  if (!(layer.thickness_m > 0) || !(layer.thickness_m < radius_m_))
    throw std::invalid_argument(fmt::format("absorbing layer: the thickness must lie in (0, R = {:g} m), got {:g} m",
                                            radius_m_, layer.thickness_m));
  layer_damping_.assign(mesh_.nodes.size(), 0.0);
  const double inner = radius_m_ - layer.thickness_m;
  for (std::size_t i = 0; i < mesh_.nodes.size(); ++i) {
    const auto& p = mesh_.nodes[i];
    const double d = std::hypot(p[0], p[1], p[2]) - inner;
    if (d <= 0) continue;
    const double x = std::min(1.0, d / layer.thickness_m);
    layer_damping_[i] = layer.alpha_max_per_s(node_cs_[i]) * std::pow(x, layer.power) * mass_[i];
  }
}

template <int N>
void CurvedElastic::element_force(std::size_t e, const double* u, const double* v, double* f) const {
  constexpr int n = N + 1, n3 = n * n * n;
  double D[n][n];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) D[i][j] = mesh_.gll.D[std::size_t(i)][std::size_t(j)];
  const std::uint32_t* nodes = mesh_.element(e);
  const double beta = beta_[e];
  double w[3][n3];
  for (int q = 0; q < n3; ++q)
    for (int i = 0; i < 3; ++i) {
      const std::size_t k = 3 * std::size_t(nodes[q]) + std::size_t(i);
      w[i][q] = v && beta > 0 ? u[k] + beta * v[k] : u[k];
    }
  double G[3][3][n3];  // G[alpha][i][q] = w |J| sigma_ij dxi_alpha/dx_j
  const double* geom = geom_.data() + e * std::size_t(n3) * kGeom;
  for (int c = 0; c < n; ++c)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        const int q = a + n * (b + n * c);
        double du[3][3];
        for (int i = 0; i < 3; ++i) {
          double s0 = 0, s1 = 0, s2 = 0;
          for (int p = 0; p < n; ++p) {
            s0 += D[a][p] * w[i][p + n * (b + n * c)];
            s1 += D[b][p] * w[i][a + n * (p + n * c)];
            s2 += D[c][p] * w[i][a + n * (b + n * p)];
          }
          du[i][0] = s0, du[i][1] = s1, du[i][2] = s2;
        }
        const double* g = geom + std::size_t(q) * kGeom;
        double gr[3][3];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) gr[i][j] = du[i][0] * g[j] + du[i][1] * g[3 + j] + du[i][2] * g[6 + j];
        const double lt = g[9] * (gr[0][0] + gr[1][1] + gr[2][2]), mu = g[10];
        double s[3][3];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) s[i][j] = mu * (gr[i][j] + gr[j][i]) + (i == j ? lt : 0.0);
        for (int al = 0; al < 3; ++al)
          for (int i = 0; i < 3; ++i)
            G[al][i][q] = s[i][0] * g[3 * al] + s[i][1] * g[3 * al + 1] + s[i][2] * g[3 * al + 2];
      }
  for (int c = 0; c < n; ++c)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        const int q = a + n * (b + n * c);
        for (int i = 0; i < 3; ++i) {
          double s = 0;
          for (int p = 0; p < n; ++p)
            s += D[p][a] * G[0][i][p + n * (b + n * c)] + D[p][b] * G[1][i][a + n * (p + n * c)] +
                 D[p][c] * G[2][i][a + n * (b + n * p)];
          f[3 * std::size_t(nodes[q]) + std::size_t(i)] -= s;
        }
      }
}

void CurvedElastic::subtract_internal_force(const double* u, const double* v, double* f) const {
  subtract_internal_force(colours_, u, v, f);
}

std::vector<std::vector<std::uint32_t>> CurvedElastic::colour_subset(const std::vector<std::uint8_t>& member) const {
  std::vector<std::vector<std::uint32_t>> out(colours_.size());
  for (std::size_t c = 0; c < colours_.size(); ++c)
    for (auto e : colours_[c])
      if (member[e]) out[c].push_back(e);
  return out;
}

void CurvedElastic::subtract_internal_force(const std::vector<std::vector<std::uint32_t>>& subset, const double* u,
                                            const double* v, double* f) const {
  for (const auto& list : subset) {
    const auto count = static_cast<long>(list.size());
#pragma omp parallel for schedule(static)
    for (long k = 0; k < count; ++k) {
      const std::size_t e = list[std::size_t(k)];
      switch (mesh_.order) {
        case 1: element_force<1>(e, u, v, f); break;
        case 2: element_force<2>(e, u, v, f); break;
        case 3: element_force<3>(e, u, v, f); break;
        case 4: element_force<4>(e, u, v, f); break;
        case 5: element_force<5>(e, u, v, f); break;
        case 6: element_force<6>(e, u, v, f); break;
        case 7: element_force<7>(e, u, v, f); break;
        default: element_force<8>(e, u, v, f); break;
      }
    }
  }
}

}  // namespace roadvib::curved_sem
