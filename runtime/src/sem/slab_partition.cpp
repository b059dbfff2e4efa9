// Slabs of the spectral-element box along x and the packing of their ghost node planes (see the header).
#include "roadvib/sem/slab_partition.hpp"

#include <algorithm>
#include <chrono>

namespace roadvib::sem {

bool SlabLayout::local_plane(std::size_t global_ix, std::size_t& local_ix) const {
  const std::size_t first = local_e_begin * std::size_t(order);
  if (global_ix < first || global_ix >= first + local_nxn()) return false;
  local_ix = global_ix - first;
  return true;
}

SlabLayout slab_layout(std::size_t nex, int order, int rank, int ranks) {
  if (ranks < 1 || rank < 0 || rank >= ranks || order < 1) throw std::invalid_argument("slab_layout: bad rank or order");
  if (nex < 2 * std::size_t(ranks) - 1)
    throw std::invalid_argument("slab_layout: the box has too few element columns along x for this many ranks");
  SlabLayout s;
  s.rank = rank, s.ranks = ranks, s.order = order, s.global_nex = nex;
  // The columns each rank computes (its own, and the ghost column above rank 0) as even as they can be.
  const std::size_t total = nex + std::size_t(ranks) - 1, base = total / std::size_t(ranks),
                    extra = total % std::size_t(ranks);
  auto computed = [&](std::size_t q) { return base + (q < extra ? 1 : 0); };
  for (std::size_t q = 0; q < std::size_t(rank); ++q) s.e_begin += computed(q) - (q > 0 ? 1 : 0);
  s.e_end = s.e_begin + computed(std::size_t(rank)) - (rank > 0 ? 1 : 0);
  s.local_e_begin = rank > 0 ? s.e_begin - 1 : 0;
  const std::size_t n = std::size_t(order);
  s.own_lo = (s.e_begin - s.local_e_begin) * n;
  s.own_hi = (s.e_end - s.local_e_begin) * n + (rank + 1 == ranks ? 1 : 0);
  return s;
}

BoxGrid slab_grid(const BoxGrid& global, const SlabLayout& s) {
  BoxGrid g = global;
  g.x_m.assign(global.x_m.begin() + long(s.local_e_begin), global.x_m.begin() + long(s.e_end) + 1);
  if (s.rank > 0) g.faces[x_min] = Face::free;
  if (s.rank + 1 < s.ranks) g.faces[x_max] = Face::free;
  return g;
}

bool slab_element(const BoxGrid& global, const SlabLayout& s, std::size_t e, std::size_t& local) {
  const std::size_t ex = e % global.nex(), ey = (e / global.nex()) % global.ney(), ez = e / (global.nex() * global.ney());
  if (ex < s.local_e_begin || ex >= s.e_end) return false;
  local = (ex - s.local_e_begin) + s.local_nex() * (ey + global.ney() * ez);
  return true;
}

bool absorbing_layer_fits_slabs(const BoxGrid& global, const SlabLayout& s, double L) {
  if (L <= 0 || s.ranks == 1) return true;
  const double tol = 1e-9 * (global.x_m.back() - global.x_m.front());
  const auto one = slab_layout(global.nex(), s.order, 1, s.ranks);
  const auto last = slab_layout(global.nex(), s.order, s.ranks - 1, s.ranks);
  const bool lo_ok = global.faces[x_min] != Face::absorbing || global.x_m[one.local_e_begin] >= global.x_m.front() + L - tol;
  const bool hi_ok = global.faces[x_max] != Face::absorbing || global.x_m[last.e_begin] <= global.x_m.back() - L + tol;
  return lo_ok && hi_ok;
}

Halo::Halo(SlabLayout layout, BoxGrid global)
    : layout_(layout), global_(std::move(global)), nxn_(layout.local_nxn()), nyn_(global_.nyn()), nzn_(global_.nzn()) {
  if (global_.nex() != layout_.global_nex || global_.order != layout_.order)
    throw std::invalid_argument("Halo: the layout is not of this grid");
}

int Halo::column_owner(std::size_t ex) const {
  for (int r = 0; r < layout_.ranks; ++r)
    if (ex < slab_layout(layout_.global_nex, layout_.order, r, layout_.ranks).e_end) return r;
  throw std::out_of_range("Halo::column_owner: no such element column");
}

bool Halo::local_node(std::size_t global_node, std::size_t& local) const {
  const std::size_t gx = global_node % global_.nxn(), rest = global_node / global_.nxn();
  std::size_t lx = 0;
  if (!layout_.local_plane(gx, lx)) return false;
  local = lx + nxn_ * rest;
  return true;
}

void Halo::pack(const double* v, std::size_t lo, std::size_t hi, std::vector<double>& buf) const {
  buf.resize((hi - lo) * nyn_ * nzn_ * 3);
  std::size_t k = 0;
  for (std::size_t iz = 0; iz < nzn_; ++iz)
    for (std::size_t iy = 0; iy < nyn_; ++iy)
      for (std::size_t ix = lo; ix < hi; ++ix)
        for (std::size_t c = 0; c < 3; ++c) buf[k++] = v[3 * (ix + nxn_ * (iy + nyn_ * iz)) + c];
}

void Halo::unpack(double* v, std::size_t lo, std::size_t hi, const std::vector<double>& buf) const {
  if (buf.size() != (hi - lo) * nyn_ * nzn_ * 3) throw std::logic_error("Halo: a neighbour sent a plane of another size");
  std::size_t k = 0;
  for (std::size_t iz = 0; iz < nzn_; ++iz)
    for (std::size_t iy = 0; iy < nyn_; ++iy)
      for (std::size_t ix = lo; ix < hi; ++ix)
        for (std::size_t c = 0; c < 3; ++c) v[3 * (ix + nxn_ * (iy + nyn_ * iz)) + c] = buf[k++];
}

void Halo::update_ghosts(double* v) const {
  const SlabLayout& s = layout_;
  if (s.ranks == 1) return;
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = std::size_t(s.order);
  const bool lower = s.rank > 0, upper = s.rank + 1 < s.ranks;
  // To rank - 1: its upper ghost plane, our first owned one. To rank + 1: its ghost element's N planes, our
  // last N owned ones.
  to_lower_.clear(), to_upper_.clear(), from_lower_.clear(), from_upper_.clear();
  if (lower) pack(v, s.own_lo, s.own_lo + 1, to_lower_);
  if (upper) pack(v, s.own_hi - n, s.own_hi, to_upper_);
  if (lower) from_lower_.resize(s.own_lo * nyn_ * nzn_ * 3);
  if (upper) from_upper_.resize((nxn_ - s.own_hi) * nyn_ * nzn_ * 3);
  exchange(to_lower_, to_upper_, from_lower_, from_upper_);
  if (lower) unpack(v, 0, s.own_lo, from_lower_);
  if (upper) unpack(v, s.own_hi, nxn_, from_upper_);
  ++updates_;
  update_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Halo::Pattern Halo::pattern(const std::vector<std::uint8_t>& node_flag) const {
  const SlabLayout& s = layout_;
  Pattern p;
  if (s.ranks == 1) return p;
  const std::size_t n = std::size_t(s.order);
  auto add = [&](std::size_t lo, std::size_t hi, std::vector<std::size_t>& list) {
    for (std::size_t iz = 0; iz < nzn_; ++iz)
      for (std::size_t iy = 0; iy < nyn_; ++iy)
        for (std::size_t ix = lo; ix < hi; ++ix) {
          const std::size_t node = ix + nxn_ * (iy + nyn_ * iz);
          if (node_flag[node])
            for (std::size_t c = 0; c < 3; ++c) list.push_back(3 * node + c);
        }
  };
  if (s.rank > 0) add(s.own_lo, s.own_lo + 1, p.send_lower), add(0, s.own_lo, p.recv_lower);
  if (s.rank + 1 < s.ranks) add(s.own_hi - n, s.own_hi, p.send_upper), add(s.own_hi, nxn_, p.recv_upper);
  return p;
}

Halo::Pattern Halo::upper_plane_pattern() const {
  std::vector<std::uint8_t> all(nxn_ * nyn_ * nzn_, 1);
  Pattern p = pattern(all);
  p.send_upper.clear(), p.recv_lower.clear();
  return p;
}

void Halo::update_ghosts(double* v, const Pattern& p) const {
  if (layout_.ranks == 1) return;
  const auto start = std::chrono::steady_clock::now();
  auto gather = [&](const std::vector<std::size_t>& list, std::vector<double>& buf) {
    buf.resize(list.size());
    for (std::size_t k = 0; k < list.size(); ++k) buf[k] = v[list[k]];
  };
  gather(p.send_lower, to_lower_), gather(p.send_upper, to_upper_);
  from_lower_.resize(p.recv_lower.size()), from_upper_.resize(p.recv_upper.size());
  exchange(to_lower_, to_upper_, from_lower_, from_upper_);
  for (std::size_t k = 0; k < p.recv_lower.size(); ++k) v[p.recv_lower[k]] = from_lower_[k];
  for (std::size_t k = 0; k < p.recv_upper.size(); ++k) v[p.recv_upper[k]] = from_upper_[k];
  ++updates_;
  update_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::size_t Halo::values_sent_per_update() const {
  const std::size_t interfaces = std::size_t(layout_.ranks - 1);
  return interfaces * (std::size_t(layout_.order) + 1) * nyn_ * nzn_ * 3;
}

}  // namespace roadvib::sem
