// Surface or volume snapshots of the spectral-element box as VTU + PVD (see the header).
#include "roadvib/sem/box_snapshots.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace roadvib::sem {

namespace {

/// A piece's points and cells as one vector of doubles (node ids and cell types are exact in a double below
/// 2^53): [points, cells, connectivity length, then per point xyz, per cell type, then the connectivity].
std::vector<double> encode_piece(const std::vector<std::array<double, 3>>& points, const vtk::Cells& cells) {
  std::vector<double> x{double(points.size()), double(cells.size()), double(cells.connectivity.size())};
  for (const auto& p : points) x.insert(x.end(), p.begin(), p.end());
  for (auto t : cells.types) x.push_back(double(t));
  for (auto c : cells.connectivity) x.push_back(double(c));
  return x;
}

std::pair<std::vector<std::array<double, 3>>, vtk::Cells> decode_piece(const std::vector<double>& x) {
  const auto np = std::size_t(x[0]), nc = std::size_t(x[1]), nk = std::size_t(x[2]);
  std::pair<std::vector<std::array<double, 3>>, vtk::Cells> piece;
  std::size_t k = 3;
  for (std::size_t i = 0; i < np; ++i, k += 3) piece.first.push_back({x[k], x[k + 1], x[k + 2]});
  for (std::size_t i = 0; i < nc; ++i) piece.second.types.push_back(vtk::CellType(std::uint8_t(x[k++])));
  for (std::size_t i = 0; i < nk; ++i) piece.second.connectivity.push_back(std::size_t(x[k++]));
  return piece;
}

}  // namespace

BoxSnapshots::BoxSnapshots(const ElasticBox& box, OutputDir* dir, Part part, int every_steps, std::string name)
    : box_(box), dir_(dir), every_(every_steps), name_(std::move(name)) {
  if (every_ <= 0) return;
  const Halo* halo = box.halo();
  if (halo) first_column_ = halo->layout().e_begin - halo->layout().local_e_begin;
  if (part == Part::surface)
    build_surface();
  else
    build_volume();
  if (halo) {
    auto all = halo->gather(encode_piece(points_, cells_), 0);
    for (const auto& x : all) pieces_.push_back(decode_piece(x));
  }
}

std::string BoxSnapshots::listed_file(std::size_t k) const {
  return fmt::format("snapshots/{}_{:05d}.{}", name_, k, box_.halo() ? "pvtu" : "vtu");
}

std::string BoxSnapshots::piece_file(std::size_t k, int rank) const { return fmt::format("{}_{:05d}_p{}.vtu", name_, k, rank); }

std::vector<std::string> BoxSnapshots::files(std::size_t k) const {
  std::vector<std::string> out{listed_file(k)};
  if (const Halo* halo = box_.halo())
    for (int r = 0; r < halo->layout().ranks; ++r) out.push_back("snapshots/" + piece_file(k, r));
  return out;
}

void BoxSnapshots::build_volume() {
  const BoxGrid& g = box_.grid();
  const auto xs = node_coordinates(g.x_m, box_.gll()), ys = node_coordinates(g.y_m, box_.gll()),
             zs = node_coordinates(g.z_m, box_.gll());
  const std::size_t nx = g.nxn(), ny = g.nyn(), nz = g.nzn(), i0 = first_column_ * std::size_t(g.order);
  const std::size_t px = nx - i0;  // points along x (from node plane i0)
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = i0; i < nx; ++i) {
        nodes_.push_back(g.node(i, j, k));
        points_.push_back({xs[i], ys[j], zs[k]});
      }
  auto point = [&](std::size_t i, std::size_t j, std::size_t k) { return (i - i0) + px * (j + ny * k); };
  for (std::size_t k = 0; k + 1 < nz; ++k)
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = i0; i + 1 < nx; ++i) {
        const std::size_t a = point(i, j, k), b = point(i, j, k + 1);
        cells_.add(vtk::CellType::hexahedron, {a, a + 1, a + 1 + px, a + px, b, b + 1, b + 1 + px, b + px});
      }
}

void BoxSnapshots::build_surface() {
  const BoxGrid& g = box_.grid();
  const std::size_t n = std::size_t(g.order), nex = g.nex(), ney = g.ney(), nxn = g.nxn(), nyn = g.nyn();
  // Node level along z of each element column's top face (its topmost non-void element); -1: all void.
  std::vector<long> top(nex * ney, -1);
  for (std::size_t ey = 0; ey < ney; ++ey)
    for (std::size_t ex = 0; ex < nex; ++ex)
      for (std::size_t ez = g.nez(); ez-- > 0;)
        if (!box_.is_void(g.element(ex, ey, ez))) {
          top[ex + nex * ey] = long((ez + 1) * n);
          break;
        }
  std::vector<std::array<std::size_t, 4>> quads;  // grid nodes, counter-clockwise seen from outside
  const std::size_t c0 = first_column_;  // on a slab, its owned columns only
  for (std::size_t j = 0; j + 1 < nyn; ++j)
    for (std::size_t i = c0 * n; i + 1 < nxn; ++i) {
      const long k = top[i / n + nex * (j / n)];
      if (k < 0) continue;
      const auto kk = std::size_t(k);
      quads.push_back({g.node(i, j, kk), g.node(i + 1, j, kk), g.node(i + 1, j + 1, kk), g.node(i, j + 1, kk)});
    }
  // Vertical faces where neighbouring columns end at different heights, facing the lower column (an all-void
  // column counts as ending at the box's bottom).
  auto level = [&](std::size_t ex, std::size_t ey) { return std::size_t(std::max(0L, top[ex + nex * ey])); };
  // Quads of one face between levels a and b; node_at(s, k) in its order faces the side named at the call,
  // as_is: the lower column lies on that side (else the order is reversed).
  auto side = [&](std::size_t a, std::size_t b, bool as_is, auto&& node_at, std::size_t along0) {
    for (std::size_t s = along0; s < along0 + n; ++s)
      for (std::size_t k = std::min(a, b); k < std::max(a, b); ++k) {
        std::array<std::size_t, 4> q{node_at(s, k), node_at(s + 1, k), node_at(s + 1, k + 1), node_at(s, k + 1)};
        if (!as_is) std::swap(q[1], q[3]);
        quads.push_back(q);
      }
  };
  for (std::size_t ey = 0; ey < ney; ++ey)
    for (std::size_t ex = c0 > 0 ? c0 - 1 : 0; ex + 1 < nex; ++ex) {  // plane x = x_m[ex + 1]; (s, k) = (y, z): normal +x
      const std::size_t a = level(ex, ey), b = level(ex + 1, ey), i = (ex + 1) * n;
      if (a != b) side(a, b, b < a, [&](std::size_t j, std::size_t k) { return g.node(i, j, k); }, ey * n);
    }
  for (std::size_t ey = 0; ey + 1 < ney; ++ey)
    for (std::size_t ex = c0; ex < nex; ++ex) {  // plane y = y_m[ey + 1]; (s, k) = (x, z) has normal -y
      const std::size_t a = level(ex, ey), b = level(ex, ey + 1), j = (ey + 1) * n;
      if (a != b) side(a, b, a < b, [&](std::size_t i, std::size_t k) { return g.node(i, j, k); }, ex * n);
    }
  for (const auto& q : quads) nodes_.insert(nodes_.end(), q.begin(), q.end());
  std::sort(nodes_.begin(), nodes_.end());
  nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
  const auto xs = node_coordinates(g.x_m, box_.gll()), ys = node_coordinates(g.y_m, box_.gll()),
             zs = node_coordinates(g.z_m, box_.gll());
  for (std::size_t nd : nodes_) points_.push_back({xs[nd % nxn], ys[(nd / nxn) % nyn], zs[nd / (nxn * nyn)]});
  auto id = [&](std::size_t nd) { return std::size_t(std::lower_bound(nodes_.begin(), nodes_.end(), nd) - nodes_.begin()); };
  for (const auto& q : quads) cells_.add(vtk::CellType::quad, {id(q[0]), id(q[1]), id(q[2]), id(q[3])});
}

void BoxSnapshots::record(const ExplicitStepper& s) {
  if (every_ <= 0 || calls_++ % every_ != 0) return;
  std::vector<vtk::DataArray> data{{"displacement_m", 3, {}}, {"velocity_m_s", 3, {}}};
  data[0].values.reserve(3 * nodes_.size()), data[1].values.reserve(3 * nodes_.size());
  const auto &u = s.u_prev(), &v0 = s.v_half_prev(), &v1 = s.v_half();
  for (std::size_t n : nodes_)
    for (int c = 0; c < 3; ++c) {
      const std::size_t i = 3 * n + std::size_t(c);
      data[0].values.push_back(u[i]);
      data[1].values.push_back(0.5 * (v0[i] + v1[i]));
    }
  const std::size_t k = series_.size();
  const std::string file = listed_file(k);
  if (const Halo* halo = box_.halo()) {
    // Rank 0 writes every rank's piece: displacement then velocity of its points, gathered in one message.
    std::vector<double> mine = data[0].values;
    mine.insert(mine.end(), data[1].values.begin(), data[1].values.end());
    const auto all = halo->gather(mine, 0);
    if (dir_) {
      std::vector<std::string> pieces;
      for (std::size_t r = 0; r < all.size(); ++r) {
        const auto& [points, cells] = pieces_[r];
        const auto half = all[r].begin() + long(all[r].size() / 2);
        const std::vector<vtk::DataArray> piece{{"displacement_m", 3, {all[r].begin(), half}},
                                                {"velocity_m_s", 3, {half, all[r].end()}}};
        pieces.push_back(piece_file(k, int(r)));
        vtk::write_vtu(dir_->file("snapshots/" + pieces.back()), points, cells, piece);
      }
      vtk::write_pvtu(dir_->file(file), data, {}, pieces);
    }
  } else {
    vtk::write_vtu(dir_->file(file), points_, cells_, data);
  }
  series_.add(s.t() - s.dt(), file);
}

void BoxSnapshots::resume(long calls, const std::vector<std::pair<double, std::string>>& written) {
  calls_ = calls;
  series_ = {};
  for (const auto& [t, file] : written) series_.add(t, file);
}

void BoxSnapshots::finish() {
  if (dir_ && series_.size() > 0) series_.write(dir_->file(name_ + ".pvd"));
}

}  // namespace roadvib::sem
