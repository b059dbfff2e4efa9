// ElasticBox: GLL mass, Lysmer-Kuhlemeyer dashpots and boundary springs on the box faces, the absorbing
// layer inside them, symmetry constraints, and the coloured, OpenMP-parallel element loop around the brick kernel.
#include "roadvib/sem/elastic_box.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "brick_kernel.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::sem {

namespace {

/// Calls f(ex, ey, ez, k_local_node) style loops over the nodes of one element: node index of (a, b, c).
struct ElementNodes {
  const BoxGrid& g;
  std::size_t ex, ey, ez;
  std::size_t operator()(int a, int b, int c) const {
    const auto n = std::size_t(g.order);
    return g.node(ex * n + std::size_t(a), ey * n + std::size_t(b), ez * n + std::size_t(c));
  }
};

/// Calls fn(ex, ey, ez, e, hx, hy, hz) for every element of the box that is not void (e its index, h its
/// edge lengths), in the grid's element order.
template <class Fn>
void for_each_solid_element(const ElasticBox& box, Fn&& fn) {
  const BoxGrid& g = box.grid();
  for (std::size_t ez = 0; ez < g.nez(); ++ez)
    for (std::size_t ey = 0; ey < g.ney(); ++ey)
      for (std::size_t ex = 0; ex < g.nex(); ++ex) {
        const std::size_t e = g.element(ex, ey, ez);
        if (box.is_void(e)) continue;
        fn(ex, ey, ez, e, g.x_m[ex + 1] - g.x_m[ex], g.y_m[ey + 1] - g.y_m[ey], g.z_m[ez + 1] - g.z_m[ez]);
      }
}

/// The element force loop of one order: material tables and the kernel, and the work on one element.
template <int N>
struct ForceLoop {
  using K = detail::BrickKernel<N>;
  static constexpr int P = K::P, Q = K::Q;
  const ElasticBox& box;
  const BoxGrid& g;
  K kern;
  std::vector<double> lam, mu, beta;
  std::vector<std::array<double, P>> lam_u, mu_u;  // Lame constants per GLL level of each uniform region

  explicit ForceLoop(const ElasticBox& b) : box(b), g(b.grid()) {
    kern.set_tables(box.gll());
    const std::size_t nr = box.regions().size();
    lam.resize(nr), mu.resize(nr), beta.resize(nr), lam_u.resize(nr), mu_u.resize(nr);
    for (std::size_t r = 0; r < nr; ++r) {
      lam[r] = box.regions()[r].lambda_Pa(), mu[r] = box.regions()[r].mu_Pa(), beta[r] = box.regions()[r].beta_s;
      lam_u[r].fill(lam[r]), mu_u[r].fill(mu[r]);
    }
  }

  /// f -= K_e (u + beta v) for element (ex, ey, ez); v may be null; damped_only skips undamped elements.
  void element(std::size_t ex, std::size_t ey, std::size_t ez, const double* u, const double* v, double* f,
               bool damped_only) const {
    const std::size_t e = g.element(ex, ey, ez);
    const auto r = box.region_of(e);
    if (r == ElasticBox::kVoid || (damped_only && beta[r] == 0)) return;
    const std::size_t nxn = g.nxn(), nyn = g.nyn();
    double ue[3][Q], fe[3][Q];
    const double b = v ? beta[r] : 0.0;
    const std::size_t x0 = ex * N, y0 = ey * N, z0 = ez * N;
    K::gather(nxn, nyn, x0, y0, z0, u, v, b, ue);
    const double* lk = lam_u[r].data();
    const double* mk = mu_u[r].data();
    std::array<double, P> lam_l, mu_l;
    if (box.is_layered(e)) {
      for (int k = 0; k < P; ++k) {
        const auto rk = box.level_region(e, k);
        lam_l[std::size_t(k)] = lam[rk], mu_l[std::size_t(k)] = mu[rk];
      }
      lk = lam_l.data(), mk = mu_l.data();
    }
    kern.force(ue, fe, lk, mk, g.x_m[ex + 1] - g.x_m[ex], g.y_m[ey + 1] - g.y_m[ey], g.z_m[ez + 1] - g.z_m[ez]);
    K::scatter_subtract(nxn, nyn, x0, y0, z0, fe, f);
  }

  /// All elements, in 8 colours (parity of the element indices): no two elements of a colour share a node, so
  /// each node's sum runs in the colour order whatever the number of threads. Each thread takes a run of the
  /// colour's (ey, ez) rows that holds an even share of its non-void elements (a void element costs nothing,
  /// and whole rows of them lie beside the road), in one parallel region with a barrier between colours.
  void all(const double* u, const double* v, double* f, bool damped_only) const {
    const long nex = long(g.nex()), ney = long(g.ney()), nez = long(g.nez()), off = long(box.colour_x_offset());
#pragma omp parallel if (nex * ney * nez >= 256)
    {
      const long nt = omp_get_num_threads(), t = omp_get_thread_num();
      for (int colour = 0; colour < 8; ++colour) {
        const long cx = colour & 1, cy = (colour >> 1) & 1, cz = (colour >> 2) & 1, px = (cx + off) & 1;
        const long my = (ney - cy + 1) / 2, mz = (nez - cz + 1) / 2;
        auto work = [&](long iz, long iy) { return long(box.solid_in_row(std::size_t(px), std::size_t(cy + 2 * iy), std::size_t(cz + 2 * iz))); };
        long total = 0;
        for (long iz = 0; iz < mz; ++iz)
          for (long iy = 0; iy < my; ++iy) total += work(iz, iy);
        const long lo = t * total / nt, hi = (t + 1) * total / nt;  // this thread's share of the work
        long before = 0;  // the work of the rows before this one
        for (long iz = 0; iz < mz && before < hi; ++iz)
          for (long iy = 0; iy < my && before < hi; ++iy) {
            const long w = work(iz, iy);
            if (w > 0 && before >= lo) {
              const long ez = cz + 2 * iz, ey = cy + 2 * iy;
              for (long ex = px; ex < nex; ex += 2) element(std::size_t(ex), std::size_t(ey), std::size_t(ez), u, v, f, damped_only);
            }
            before += w;
          }
#pragma omp barrier
      }
    }
  }

  /// The elements of a set, colour by colour, in one parallel region (a barrier between colours).
  void subset(const ElementSet& set, const double* u, const double* v, double* f) const {
#pragma omp parallel if (set.size() >= 64)
    for (const auto& list : set.by_colour) {
      const long n = long(list.size());
#pragma omp for schedule(static)
      for (long i = 0; i < n; ++i) {
        const std::size_t e = list[std::size_t(i)];
        const std::size_t ex = e % g.nex(), ey = (e / g.nex()) % g.ney(), ez = e / (g.nex() * g.ney());
        element(ex, ey, ez, u, v, f, false);
      }
    }
  }
};

}  // namespace

ElasticBox::ElasticBox(BoxGrid grid, std::vector<fem::Material> regions, std::vector<std::uint16_t> element_region,
                       std::vector<LayeredElement> layered)
    : grid_(std::move(grid)), gll_(make_gll(grid_.order)), regions_(std::move(regions)),
      region_(std::move(element_region)) {
  const BoxGrid& g = grid_;
  if (g.x_m.size() < 2 || g.y_m.size() < 2 || g.z_m.size() < 2) throw std::invalid_argument("ElasticBox: empty grid");
  if (region_.size() != g.n_elements()) throw std::invalid_argument("ElasticBox: one region per element needed");
  for (auto r : region_)
    if (r >= regions_.size() && r != kVoid) throw std::invalid_argument("ElasticBox: region index out of range");
  for (const auto& m : regions_) has_beta_ = has_beta_ || m.beta_s > 0;
  for (auto& row : solid_in_row_) row.assign(g.ney() * g.nez(), 0);
  for (std::size_t ez = 0; ez < g.nez(); ++ez)
    for (std::size_t ey = 0; ey < g.ney(); ++ey)
      for (std::size_t ex = 0; ex < g.nex(); ++ex)
        if (region_[g.element(ex, ey, ez)] != kVoid) ++solid_in_row_[ex & 1][ey + g.ney() * ez];
  if (!layered.empty()) {
    layer_index_.assign(g.n_elements(), kUniform);
    for (auto& l : layered) {
      if (l.element >= g.n_elements() || l.level_region.size() != std::size_t(g.order + 1))
        throw std::invalid_argument("ElasticBox: a layered element needs one region per GLL level");
      for (auto r : l.level_region)
        if (r >= regions_.size() || regions_[r].beta_s != regions_[l.level_region[0]].beta_s)
          throw std::invalid_argument("ElasticBox: the levels of a layered element must be valid regions of one beta");
      region_[l.element] = l.level_region.back();
      layer_index_[l.element] = std::uint32_t(layered_.size());
      layered_.push_back(std::move(l.level_region));
    }
  }
  const int n = g.order;
  const auto& w = gll_.w;
  mass_.assign(g.n_nodes(), 0);
  dashpot_.assign(n_dofs(), 0);
  spring_.assign(n_dofs(), 0);
  fixed_.assign(n_dofs(), 0);
  for_each_solid_element(*this, [&](std::size_t ex, std::size_t ey, std::size_t ez, std::size_t e, double hx, double hy,
                                    double hz) {
    const ElementNodes nodes{g, ex, ey, ez};
    for (int c = 0; c <= n; ++c) {
      const auto& m = regions_[level_region(e, c)];
      for (int b = 0; b <= n; ++b)
        for (int a = 0; a <= n; ++a) mass_[nodes(a, b, c)] += m.rho_kg_m3 * w[a] * w[b] * w[c] * hx * hy * hz / 8;
    }
    // Dashpots on absorbing faces: traction -rho Cp v_n normal, -rho Cs v_t tangential (Lysmer and
    // Kuhlemeyer 1969), integrated with the face's GLL weights (diagonal), with the material of each
    // node's GLL level.
    auto face = [&](int axis, bool low_side, double h1, double h2) {
      for (int q = 0; q <= n; ++q)
        for (int p = 0; p <= n; ++p) {
          const int fixed_index = low_side ? 0 : n;
          std::size_t node = 0;
          int level = q;
          if (axis == 0) node = nodes(fixed_index, p, q);
          if (axis == 1) node = nodes(p, fixed_index, q);
          if (axis == 2) node = nodes(p, q, fixed_index), level = fixed_index;
          const auto& m = regions_[level_region(e, level)];
          const double zp = m.rho_kg_m3 * m.cp_m_s(), zs = m.rho_kg_m3 * m.cs_m_s();
          const double area = w[p] * w[q] * h1 * h2 / 4;
          for (int c = 0; c < 3; ++c) dashpot_[dof(node, c)] += area * (c == axis ? zp : zs);
        }
    };
    if (ex == 0 && g.faces[x_min] == Face::absorbing) face(0, true, hy, hz);
    if (ex + 1 == g.nex() && g.faces[x_max] == Face::absorbing) face(0, false, hy, hz);
    if (ey == 0 && g.faces[y_min] == Face::absorbing) face(1, true, hx, hz);
    if (ey + 1 == g.ney() && g.faces[y_max] == Face::absorbing) face(1, false, hx, hz);
    if (ez == 0 && g.faces[z_min] == Face::absorbing) face(2, true, hx, hy);
  });
  // Nodes that belong to void elements only carry no mass: held fixed (they are not part of the model).
  for (std::size_t nd = 0; nd < g.n_nodes(); ++nd)
    if (mass_[nd] == 0)
      for (int c = 0; c < 3; ++c) fixed_[dof(nd, c)] = 1;
  // Constraints: a symmetry face holds its normal component, a fixed face all three.
  const std::size_t last[3] = {g.nxn() - 1, g.nyn() - 1, g.nzn() - 1};
  for (std::size_t iz = 0; iz < g.nzn(); ++iz)
    for (std::size_t iy = 0; iy < g.nyn(); ++iy)
      for (std::size_t ix = 0; ix < g.nxn(); ++ix) {
        const auto nd = g.node(ix, iy, iz);
        const std::size_t idx[3] = {ix, iy, iz};
        for (int f = 0; f < 5; ++f) {
          const int axis = f / 2;
          const bool on = (f % 2 == 0 || f == z_min) ? idx[axis] == 0 : idx[axis] == last[axis];
          if (!on) continue;
          if (g.faces[std::size_t(f)] == Face::symmetry) fixed_[dof(nd, axis)] = 1;
          if (g.faces[std::size_t(f)] == Face::fixed)
            for (int c = 0; c < 3; ++c) fixed_[dof(nd, c)] = 1;
        }
      }
}

void ElasticBox::set_boundary_springs(const std::array<double, 3>& src, double alpha_n, double alpha_t) {
  // K = alpha G / R per unit area: the dashpots' face weights divided by (rho c) give the areas.
  const BoxGrid& g = grid_;
  const int n = g.order;
  const auto& w = gll_.w;
  const auto xs = node_coordinates(g.x_m, gll_), ys = node_coordinates(g.y_m, gll_), zs = node_coordinates(g.z_m, gll_);
  spring_.assign(n_dofs(), 0);
  for_each_solid_element(*this, [&](std::size_t ex, std::size_t ey, std::size_t ez, std::size_t e, double hx, double hy,
                                    double hz) {
    auto face = [&](int axis, bool low_side, double h1, double h2) {
      const int fi = low_side ? 0 : n;
      for (int q = 0; q <= n; ++q)
        for (int p = 0; p <= n; ++p) {
          std::size_t ix = ex * std::size_t(n), iy = ey * std::size_t(n), iz = ez * std::size_t(n);
          int a = p, b = q, c = fi;
          if (axis == 0) a = fi, b = p, c = q;
          if (axis == 1) a = p, b = fi, c = q;
          ix += std::size_t(a), iy += std::size_t(b), iz += std::size_t(c);
          const double R = std::hypot(xs[ix] - src[0], ys[iy] - src[1], zs[iz] - src[2]);
          const double G = regions_[level_region(e, c)].mu_Pa();
          const double area = w[p] * w[q] * h1 * h2 / 4;
          for (int k = 0; k < 3; ++k) spring_[dof(g.node(ix, iy, iz), k)] += area * (k == axis ? alpha_n : alpha_t) * G / R;
        }
    };
    if (ex == 0 && g.faces[x_min] == Face::absorbing) face(0, true, hy, hz);
    if (ex + 1 == g.nex() && g.faces[x_max] == Face::absorbing) face(0, false, hy, hz);
    if (ey == 0 && g.faces[y_min] == Face::absorbing) face(1, true, hx, hz);
    if (ey + 1 == g.ney() && g.faces[y_max] == Face::absorbing) face(1, false, hx, hz);
    if (ez == 0 && g.faces[z_min] == Face::absorbing) face(2, true, hx, hy);
  });
}

AbsorbingLayer::Kind parse_absorbing_kind(const std::string& text) {
  if (text == "sponge") return AbsorbingLayer::Kind::sponge;
  if (text == "pml") return AbsorbingLayer::Kind::pml;
  throw InputError("--absorbing-kind", "must be sponge or pml, got '" + text + "'");
}

double AbsorbingLayer::alpha_max_per_s(double cs) const {
  return (power + 1) * cs * std::log(1 / round_trip_amplitude) / thickness_m;  // see the header
}

void ElasticBox::add_absorbing_layer(const AbsorbingLayer& layer) {
  const BoxGrid& g = grid_;
  for (std::size_t i = 0; i < layer_damping_.size(); ++i) dashpot_[i] -= fixed_[i] ? 0.0 : layer_damping_[i];  // replaces a layer
  layer_damping_.assign(n_dofs(), 0);
  layer_element_.clear();
  layer_thickness_ = 0;
  pml_.reset();
  if (layer.thickness_m <= 0) return;
  if (layer.kind == AbsorbingLayer::Kind::pml)
    return add_perfectly_matched_layer(
        {layer.thickness_m, layer.round_trip_amplitude, layer.power, layer.pml_alpha_per_s, layer.pml_kappa_max,
         layer.pml_speed_m_s});
  if (!(layer.round_trip_amplitude > 0 && layer.round_trip_amplitude < 1) || layer.power < 0)
    throw std::invalid_argument("ElasticBox: an absorbing layer needs 0 < round_trip_amplitude < 1 and power >= 0");
  const double L = layer.thickness_m;
  if (!absorbing_layer_fits(g, L)) throw std::invalid_argument("ElasticBox: the absorbing layer is as thick as the box");
  const std::vector<double>* edges[3] = {&g.x_m, &g.y_m, &g.z_m};
  const auto xs = node_coordinates(g.x_m, gll_), ys = node_coordinates(g.y_m, gll_), zs = node_coordinates(g.z_m, gll_);
  // Depth into the layer along one axis (negative: inside the box's interior), the deepest of the absorbing
  // faces' (the corners take the larger).
  auto raw_depth = [&](int axis, double x) {
    const auto& e = *edges[axis];
    double d = -std::numeric_limits<double>::infinity();
    if (g.faces[std::size_t(2 * axis)] == Face::absorbing) d = std::max(d, L - (x - e.front()));
    if (axis < 2 && g.faces[std::size_t(2 * axis + 1)] == Face::absorbing) d = std::max(d, L - (e.back() - x));
    return std::min(d, L);
  };
  auto depth = [&](int axis, double x) { return std::max(0.0, raw_depth(axis, x)); };
  // Elements wholly inside the layer: even their innermost corner lies in it.
  layer_thickness_ = L;
  layer_element_.assign(g.n_elements(), 0);
  for (std::size_t ez = 0; ez < g.nez(); ++ez)
    for (std::size_t ey = 0; ey < g.ney(); ++ey)
      for (std::size_t ex = 0; ex < g.nex(); ++ex) {
        double inner = std::numeric_limits<double>::infinity();
        for (int c = 0; c < 8; ++c) {
          const double d = std::max({raw_depth(0, g.x_m[ex + (c & 1)]), raw_depth(1, g.y_m[ey + ((c >> 1) & 1)]),
                                     raw_depth(2, g.z_m[ez + ((c >> 2) & 1)])});
          inner = std::min(inner, d);
        }
        layer_element_[g.element(ex, ey, ez)] = inner >= -1e-9 * L;
      }
  std::vector<double> dx(xs.size()), dy(ys.size()), dz(zs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) dx[i] = depth(0, xs[i]);
  for (std::size_t i = 0; i < ys.size(); ++i) dy[i] = depth(1, ys[i]);
  for (std::size_t i = 0; i < zs.size(); ++i) dz[i] = depth(2, zs[i]);
  const int n = g.order;
  const auto& w = gll_.w;
  for_each_solid_element(*this, [&](std::size_t ex, std::size_t ey, std::size_t ez, std::size_t e, double hx, double hy,
                                    double hz) {
    const ElementNodes nodes{g, ex, ey, ez};
    for (int c = 0; c <= n; ++c) {
      const auto& m = regions_[level_region(e, c)];
      const double amax = layer.alpha_max_per_s(m.cs_m_s());
      const std::size_t iz = ez * std::size_t(n) + std::size_t(c);
      for (int b = 0; b <= n; ++b)
        for (int a = 0; a <= n; ++a) {
          const std::size_t ix = ex * std::size_t(n) + std::size_t(a), iy = ey * std::size_t(n) + std::size_t(b);
          const double d = std::max({dx[ix], dy[iy], dz[iz]});
          if (d <= 0) continue;
          const double alpha = amax * std::pow(d / L, layer.power);
          const double mass = m.rho_kg_m3 * w[a] * w[b] * w[c] * hx * hy * hz / 8;  // this element's share
          const std::size_t nd = nodes(a, b, c);
          for (int k = 0; k < 3; ++k) layer_damping_[dof(nd, k)] += alpha * mass;
        }
    }
  });
  for (std::size_t i = 0; i < n_dofs(); ++i)
    if (!fixed_[i]) dashpot_[i] += layer_damping_[i];
}

void ElasticBox::add_perfectly_matched_layer(const PmlSettings& settings) {
  add_absorbing_layer(AbsorbingLayer{});  // removes a layer there was
  auto pml = std::make_shared<const PerfectlyMatchedLayer>(*this, settings);
  layer_damping_ = pml->damping_n_s_m();
  for (std::size_t i = 0; i < n_dofs(); ++i) layer_damping_[i] = fixed_[i] ? 0.0 : layer_damping_[i], dashpot_[i] += layer_damping_[i];
  layer_element_ = pml->element_in_layer();
  layer_thickness_ = settings.thickness_m;
  pml_ = std::move(pml);
}

namespace {
/// Calls fn(ForceLoop<N>) for the grid's order.
template <class Fn>
void with_order(const ElasticBox& b, Fn&& fn) {
  detail::with_order<ForceLoop>(b.grid().order, "ElasticBox", std::forward<Fn>(fn), b);
}

}  // namespace

void ElasticBox::subtract_internal_force(const double* u, const double* v, double* f) const {
  with_order(*this, [&](const auto& loop) { loop.all(u, has_beta_ ? v : nullptr, f, false); });
}

void ElasticBox::subtract_damped_internal_force(const double* u, double* f) const {
  with_order(*this, [&](const auto& loop) { loop.all(u, nullptr, f, true); });
}

void ElasticBox::subtract_internal_force(const ElementSet& set, const double* u, const double* v, double* f) const {
  with_order(*this, [&](const auto& loop) { loop.subset(set, u, has_beta_ ? v : nullptr, f); });
}

void ElasticBox::set_halo(std::shared_ptr<const Halo> halo) {
  if (halo && (halo->layout().local_nxn() != grid_.nxn() || halo->layout().order != grid_.order))
    throw std::invalid_argument("ElasticBox::set_halo: the slab's layout does not match the box's grid");
  if (pml_) throw std::logic_error("ElasticBox::set_halo: before the perfectly matched layer (it takes the colours)");
  halo_ = std::move(halo);
  colour_x_offset_ = halo_ ? halo_->layout().local_e_begin & 1 : 0;
}

ElementSet ElasticBox::element_set(const std::vector<std::uint8_t>& member) const {
  if (member.size() != grid_.n_elements()) throw std::invalid_argument("ElasticBox::element_set: one flag per element");
  ElementSet s;
  for (std::size_t ez = 0; ez < grid_.nez(); ++ez)
    for (std::size_t ey = 0; ey < grid_.ney(); ++ey)
      for (std::size_t ex = 0; ex < grid_.nex(); ++ex) {
        const std::size_t e = grid_.element(ex, ey, ez);
        if (member[e] && !is_void(e))
          s.by_colour[((ex + colour_x_offset()) & 1) | ((ey & 1) << 1) | ((ez & 1) << 2)].push_back(std::uint32_t(e));
      }
  return s;
}

}  // namespace roadvib::sem
