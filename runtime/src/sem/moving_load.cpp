// Moving tyre loads: time interpolation of the wheel histories, placement of the wheel patches, their
// validation against the road strip, the box and the force file's time range, and consistent nodal forces
// by exact Gauss-Legendre integration of the GLL basis over each patch-element overlap.
#include "roadvib/sem/moving_load.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "roadvib/common/error.hpp"

namespace roadvib::sem {

namespace {

/// Gauss-Legendre rule of m points on [-1, 1] (exact to degree 2m - 1) by Golub and Welsch (Math. Comp. 23
/// (1969) 221): the nodes are the eigenvalues of the symmetric Jacobi matrix of the Legendre recurrence,
/// off-diagonal b_k = k / sqrt(4 k^2 - 1), and w_j = 2 v_{0j}^2 with v_j the normalised eigenvectors.
void gauss_legendre(int m, std::vector<double>& x, std::vector<double>& w) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, m);
  for (int k = 1; k < m; ++k) J(k, k - 1) = J(k - 1, k) = k / std::sqrt(4.0 * k * k - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J);
  x.resize(std::size_t(m));
  w.resize(std::size_t(m));
  for (int j = 0; j < m; ++j) {
    x[std::size_t(j)] = es.eigenvalues()(j);
    w[std::size_t(j)] = 2 * es.eigenvectors()(0, j) * es.eigenvectors()(0, j);
  }
}

/// \int_{a}^{b} l_k(xi(x)) dx, k = 0..N, over [a, b] inside the element [e0, e1] (xi = 2 (x - e0) / h - 1),
/// by the Gauss-Legendre rule (gx, gw) mapped onto [a, b].
std::vector<double> basis_integrals(const Gll& gll, const std::vector<double>& gx, const std::vector<double>& gw,
                                    double e0, double e1, double a, double b) {
  std::vector<double> I(std::size_t(gll.order) + 1, 0.0);
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a), h = e1 - e0;
  for (std::size_t q = 0; q < gx.size(); ++q) {
    const double xq = mid + half * gx[q];
    const auto l = lagrange_basis(gll, 2 * (xq - e0) / h - 1);
    for (std::size_t k = 0; k < I.size(); ++k) I[k] += gw[q] * half * l[k];
  }
  return I;
}

/// Per element of `edges` overlapping [a, b]: (element, integrals of its basis over the overlap).
std::vector<std::pair<std::size_t, std::vector<double>>> axis_integrals(const std::vector<double>& edges,
                                                                        const Gll& gll,
                                                                        const std::vector<double>& gx,
                                                                        const std::vector<double>& gw, double a,
                                                                        double b) {
  std::vector<std::pair<std::size_t, std::vector<double>>> out;
  a = std::max(a, edges.front());
  b = std::min(b, edges.back());
  auto it = std::upper_bound(edges.begin(), edges.end(), a);
  std::size_t e = it == edges.begin() ? 0 : std::size_t(it - edges.begin()) - 1;
  for (; e + 1 < edges.size() && edges[e] < b; ++e) {
    const double lo = std::max(a, edges[e]), hi = std::min(b, edges[e + 1]);
    if (hi > lo) out.emplace_back(e, basis_integrals(gll, gx, gw, edges[e], edges[e + 1], lo, hi));
  }
  return out;
}

}  // namespace

/// add_patch_forces on a grid with a given Gauss-Legendre rule (exact to degree >= N).
void add_patch_forces(const BoxGrid& g, const Gll& gll, const std::vector<double>& gl_x, const std::vector<double>& gl_w,
                      double x0, double x1, double y0, double y1, double F,
                      std::vector<std::pair<std::size_t, double>>& out);

namespace {
/// The grid loads are placed on: the whole box's, also for one process's slab of it (whose run maps the
/// whole box's DOFs to its own).
const BoxGrid& load_grid(const ElasticBox& box) { return box.halo() ? box.halo()->global_grid() : box.grid(); }
}  // namespace

LoadPart parse_load_part(const std::string& s) {
  if (s == "total") return LoadPart::total;
  if (s == "dynamic") return LoadPart::dynamic;
  throw InputError("--load", fmt::format("must be total (static + dynamic) or dynamic, got '{}'", s));
}

const char* to_string(LoadPart p) { return p == LoadPart::total ? "total" : "dynamic"; }

MovingTyreLoads::MovingTyreLoads(const ElasticBox& box, const AxleForces& forces, MovingLoadOptions options)
    : MovingTyreLoads(box, wheels_from_axles(forces, options.track_width_m), options) {}

MovingTyreLoads::MovingTyreLoads(const ElasticBox& box, WheelForces forces, MovingLoadOptions options)
    : grid_(load_grid(box)), gll_(box.gll()), forces_(std::move(forces)), opt_(options) {
  const MovingLoadOptions& o = opt_;
  const BoxGrid& g = grid_;
  const std::string& src = forces_.source;
  require(forces_.n_wheels() > 0, "--forces", fmt::format("{}: no wheel", src));
  require(forces_.t_s.size() >= 2, "--forces", fmt::format("{}: needs at least two samples", src));
  for (std::size_t k = 1; k < forces_.t_s.size(); ++k)
    require(forces_.t_s[k] > forces_.t_s[k - 1], "--forces", fmt::format("{}: times must increase strictly", src));
  for (std::size_t j = 0; j < forces_.n_wheels(); ++j) {
    const auto& w = forces_.wheels[j];
    const std::size_t n = forces_.t_s.size();
    require(w.x_m.size() == n && w.y_m.size() == n && w.F_N.size() == n && w.F_dynamic_N.size() == n, "--forces",
            fmt::format("{}: every wheel needs one value per sample ({} has not)", src, wheel_name(j)));
    for (double y : w.y_m) require(std::isfinite(y), "--forces", fmt::format("{}: {}'s y must be finite", src, wheel_name(j)));
  }

  require(std::isfinite(o.patch_length_m) && o.patch_length_m > 0 && std::isfinite(o.patch_width_m) &&
              o.patch_width_m > 0,
          "contact patch",
          fmt::format("length and width must be positive, got {:g} m x {:g} m", o.patch_length_m, o.patch_width_m));
  if (!forces_.per_wheel)
    require(std::isfinite(forces_.track_width_m) && forces_.track_width_m >= o.patch_width_m, "track width",
            fmt::format("must be at least the patch width {:g} m (the two wheels' patches must not overlap), got {:g} m",
                        o.patch_width_m, forces_.track_width_m));
  require(std::isfinite(o.y_path_m), "y_path_m", "must be finite");
  require(std::isfinite(o.x_shift_m), "x_shift_m", "must be finite");
  require(!std::isnan(o.y_road_min_m) && !std::isnan(o.y_road_max_m) && o.y_road_max_m > o.y_road_min_m, "road strip",
          fmt::format("y_road_max_m must exceed y_road_min_m, got y = {:g}..{:g} m", o.y_road_min_m, o.y_road_max_m));

  const double bx0 = g.x_m.front(), bx1 = g.x_m.back(), by0 = g.y_m.front(), by1 = g.y_m.back();
  const bool road_given = std::isfinite(o.y_road_min_m) || std::isfinite(o.y_road_max_m);
  const double tol = 1e-9 * std::max(by1 - by0, bx1 - bx0);
  if (road_given && o.patch_width_m > o.y_road_max_m - o.y_road_min_m + tol)
    throw InputError("contact patch", fmt::format("the patch width {:g} m is larger than the road (y = {:g}..{:g} m, "
                                                  "{:g} m wide)",
                                                  o.patch_width_m, o.y_road_min_m, o.y_road_max_m,
                                                  o.y_road_max_m - o.y_road_min_m));
  if (o.patch_width_m > by1 - by0 + tol || o.patch_length_m > bx1 - bx0 + tol)
    throw InputError("contact patch", fmt::format("the patch ({:g} m x {:g} m) is larger than the box (x = {:g}..{:g} m, "
                                                  "y = {:g}..{:g} m)",
                                                  o.patch_length_m, o.patch_width_m, bx0, bx1, by0, by1));
  // A wheel whose y is constant is checked now; one whose y varies, over the run (validate, nodal_forces).
  for (std::size_t j = 0; j < forces_.n_wheels(); ++j) {
    const auto& y = forces_.wheels[j].y_m;
    if (std::all_of(y.begin(), y.end(), [&](double v) { return v == y.front(); })) check_y(j, o.y_path_m + y.front(), -1);
  }
  // ceil((N + 1) / 2) points integrate degree N exactly (2m - 1 >= N).
  gauss_legendre((g.order + 2) / 2, gl_x_, gl_w_);
}

std::string MovingTyreLoads::wheel_name(std::size_t j) const {
  const auto& w = forces_.wheels.at(j);
  if (forces_.per_wheel) return fmt::format("wheel {}", j + 1);
  return fmt::format("axle {}'s wheel at y_path_m {} track/2", w.axle, w.y_m.empty() || w.y_m.front() < 0 ? "-" : "+");
}

std::pair<std::size_t, double> MovingTyreLoads::bracket(double t) const {
  const auto& ts = forces_.t_s;
  const double tol = 1e-9 * (ts.back() - ts.front());
  if (!(t >= ts.front() - tol && t <= ts.back() + tol))
    throw InputError("--forces", fmt::format("{} covers t = {:g}..{:g} s, the run needs t = {:g} s", forces_.source,
                                             ts.front(), ts.back(), t));
  t = std::clamp(t, ts.front(), ts.back());
  auto k = std::size_t(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  k = std::clamp<std::size_t>(k, 1, ts.size() - 1) - 1;
  return {k, (t - ts[k]) / (ts[k + 1] - ts[k])};
}

void MovingTyreLoads::check_x(std::size_t j, double x_box, double t) const {
  const BoxGrid& g = grid_;
  const double x0 = x_box - 0.5 * opt_.patch_length_m, x1 = x_box + 0.5 * opt_.patch_length_m;
  const double tol = 1e-9 * (g.x_m.back() - g.x_m.front());
  if (x0 >= g.x_m.front() - tol && x1 <= g.x_m.back() + tol) return;
  const auto& w = forces_.wheels[j];
  const std::string who = forces_.per_wheel ? fmt::format("wheel {}", j + 1) : fmt::format("axle {}", w.axle);
  const std::string column = forces_.per_wheel ? fmt::format("x_wheel{}_m", j + 1) : fmt::format("x_axle{}_m", w.axle);
  throw InputError("--forces " + column,
                   fmt::format("{}'s contact patch reaches x = {:g}..{:g} m at t = {:g} s ({} = {:g} m, x_shift_m = {:g} "
                               "m), outside the box x = {:g}..{:g} m: shorten the run, change x_shift_m or the speed, "
                               "or enlarge the box",
                               who, x0, x1, t, column, x_box - opt_.x_shift_m, opt_.x_shift_m, g.x_m.front(),
                               g.x_m.back()));
}

void MovingTyreLoads::check_y(std::size_t j, double y_box, double t) const {
  const MovingLoadOptions& o = opt_;
  const BoxGrid& g = grid_;
  const double bx0 = g.x_m.front(), bx1 = g.x_m.back(), by0 = g.y_m.front(), by1 = g.y_m.back();
  const bool road_given = std::isfinite(o.y_road_min_m) || std::isfinite(o.y_road_max_m);
  const double tol = 1e-9 * std::max(by1 - by0, bx1 - bx0);
  const double y0 = y_box - 0.5 * o.patch_width_m, y1 = y_box + 0.5 * o.patch_width_m;
  const bool off_road = road_given && (y0 < o.y_road_min_m - tol || y1 > o.y_road_max_m + tol);
  const bool off_box = y0 < by0 - tol || y1 > by1 + tol;
  if (!off_road && !off_box) return;
  const std::string where = off_road ? fmt::format("the road strip y = {:g}..{:g} m", o.y_road_min_m, o.y_road_max_m)
                                     : fmt::format("the box y = {:g}..{:g} m", by0, by1);
  if (!forces_.per_wheel)
    throw InputError("contact patch",
                     fmt::format("the wheel at y_path_m {} track/2: its patch y = {:g}..{:g} m (y_path_m {:g}, track {:g} "
                                 "m, width {:g} m) leaves {}",
                                 y_box < o.y_path_m ? "-" : "+", y0, y1, o.y_path_m, forces_.track_width_m,
                                 o.patch_width_m, where));
  throw InputError(fmt::format("--forces y_wheel{}_m", j + 1),
                   fmt::format("wheel {} (y = {:g} m in the vehicle frame{}): its patch y = {:g}..{:g} m (box y = "
                               "y_path_m {:g} + the wheel's y; patch width {:g} m) leaves {}",
                               j + 1, y_box - o.y_path_m, t >= 0 ? fmt::format(" at t = {:g} s", t) : std::string(),
                               y0, y1, o.y_path_m, o.patch_width_m, where));
}

void MovingTyreLoads::validate(double t_begin, double t_end) const {
  if (!(t_end >= t_begin)) throw std::invalid_argument("MovingTyreLoads::validate: t_end < t_begin");
  const auto& ts = forces_.t_s;
  const double tol = 1e-9 * (ts.back() - ts.front());
  if (t_begin < ts.front() - tol || t_end > ts.back() + tol)
    throw InputError("--forces", fmt::format("{} covers t = {:g}..{:g} s, the run needs t = {:g}..{:g} s",
                                             forces_.source, ts.front(), ts.back(), t_begin, t_end));
  // x and y are piecewise linear in t: their extremes over [t_begin, t_end] are at the ends or at samples inside.
  std::vector<double> times{t_begin};
  for (double t : ts)
    if (t > t_begin && t < t_end) times.push_back(t);
  times.push_back(t_end);
  for (double t : times)
    for (const auto& p : patches(t)) check_x(p.wheel, p.x_m, t), check_y(p.wheel, p.y_m, t);
}

std::vector<WheelPatch> MovingTyreLoads::patches(double t) const {
  const auto [k, s] = bracket(t);
  std::vector<WheelPatch> out;
  out.reserve(forces_.n_wheels());
  for (std::size_t j = 0; j < forces_.n_wheels(); ++j) {
    const auto& w = forces_.wheels[j];
    const auto& F = opt_.load == LoadPart::total ? w.F_N : w.F_dynamic_N;
    const double x = (1 - s) * w.x_m[k] + s * w.x_m[k + 1] + opt_.x_shift_m;
    // A constant y is taken as it is (no rounding of the interpolation).
    const double y = opt_.y_path_m + (w.y_m[k] == w.y_m[k + 1] ? w.y_m[k] : (1 - s) * w.y_m[k] + s * w.y_m[k + 1]);
    const double f = (1 - s) * F[k] + s * F[k + 1];
    out.push_back({j, x, y, f});
  }
  return out;
}

void MovingTyreLoads::nodal_forces(double t, std::vector<std::pair<std::size_t, double>>& out) const {
  // A canonical order of the patches, front to rear (x descending) and at equal x from -y to +y (the order
  // of an axle's two wheels before per-wheel files): the sums of the nodal forces over shared nodes, and so
  // the run, are then bitwise the same however the file numbers its wheels.
  auto ps = patches(t);
  std::stable_sort(ps.begin(), ps.end(), [](const WheelPatch& a, const WheelPatch& b) {
    return a.x_m != b.x_m ? a.x_m > b.x_m : a.y_m < b.y_m;
  });
  for (const auto& p : ps) {
    check_x(p.wheel, p.x_m, t);
    check_y(p.wheel, p.y_m, t);
    const double hl = 0.5 * opt_.patch_length_m, hw = 0.5 * opt_.patch_width_m;
    add_patch(p.x_m - hl, p.x_m + hl, p.y_m - hw, p.y_m + hw, p.force_N, out);
  }
}

void add_patch_forces(const BoxGrid& g, const Gll& gll, const std::vector<double>& gl_x, const std::vector<double>& gl_w,
                      double x0, double x1, double y0, double y1, double F,
                      std::vector<std::pair<std::size_t, double>>& out) {
  if (!(x1 > x0 && y1 > y0)) throw std::invalid_argument("add_patch_forces: empty rectangle");
  const auto n = std::size_t(g.order);
  const std::size_t iz = g.nzn() - 1;
  const double tol = 1e-9 * std::max(g.x_m.back() - g.x_m.front(), g.y_m.back() - g.y_m.front());
  if (x0 < g.x_m.front() - tol || x1 > g.x_m.back() + tol || y0 < g.y_m.front() - tol || y1 > g.y_m.back() + tol)
    throw InputError("contact patch", fmt::format("x = {:g}..{:g} m, y = {:g}..{:g} m lies outside the box (x = "
                                                  "{:g}..{:g} m, y = {:g}..{:g} m)",
                                                  x0, x1, y0, y1, g.x_m.front(), g.x_m.back(), g.y_m.front(),
                                                  g.y_m.back()));
  const double p = F / ((x1 - x0) * (y1 - y0));  // uniform pressure, Pa
  const auto ix = axis_integrals(g.x_m, gll, gl_x, gl_w, x0, x1);
  const auto iy = axis_integrals(g.y_m, gll, gl_x, gl_w, y0, y1);
  for (const auto& [ey, Iy] : iy)
    for (const auto& [ex, Ix] : ix)
      for (std::size_t b = 0; b <= n; ++b)
        for (std::size_t a = 0; a <= n; ++a)
          out.emplace_back(ElasticBox::dof(g.node(ex * n + a, ey * n + b, iz), 2), -p * Ix[a] * Iy[b]);
}


void MovingTyreLoads::add_patch(double x0, double x1, double y0, double y1, double F,
                                std::vector<std::pair<std::size_t, double>>& out) const {
  add_patch_forces(grid_, gll_, gl_x_, gl_w_, x0, x1, y0, y1, F, out);
}

void add_patch_forces(const ElasticBox& box, double x0, double x1, double y0, double y1, double F,
                      std::vector<std::pair<std::size_t, double>>& out) {
  std::vector<double> gx, gw;
  gauss_legendre((box.grid().order + 2) / 2, gx, gw);
  add_patch_forces(load_grid(box), box.gll(), gx, gw, x0, x1, y0, y1, F, out);
}

std::vector<std::pair<std::size_t, double>> axis_load_weights(const std::vector<double>& edges, const Gll& gll,
                                                              double a, double b) {
  if (!(b > a)) throw std::invalid_argument("axis_load_weights: empty interval");
  std::vector<double> gx, gw;
  gauss_legendre((gll.order + 2) / 2, gx, gw);
  const auto n = std::size_t(gll.order);
  std::vector<std::pair<std::size_t, double>> out;
  for (const auto& [e, I] : axis_integrals(edges, gll, gx, gw, a, b))
    for (std::size_t k = 0; k <= n; ++k) out.emplace_back(e * n + k, I[k] / (b - a));
  return out;
}

void add_node_line_forces(const ElasticBox& box, std::size_t ix, double y0, double y1, double F,
                          std::vector<std::pair<std::size_t, double>>& out) {
  const BoxGrid& g = load_grid(box);
  if (ix >= g.nxn()) throw std::invalid_argument("add_node_line_forces: x node outside the box");
  const double tol = 1e-9 * (g.y_m.back() - g.y_m.front());
  if (!(y1 > y0) || y0 < g.y_m.front() - tol || y1 > g.y_m.back() + tol)
    throw InputError("contact patch", fmt::format("y = {:g}..{:g} m lies outside the box (y = {:g}..{:g} m)", y0, y1,
                                                  g.y_m.front(), g.y_m.back()));
  const std::size_t iz = g.nzn() - 1;
  for (const auto& [iy, w] : axis_load_weights(g.y_m, box.gll(), y0, y1))
    out.emplace_back(ElasticBox::dof(g.node(ix, iy, iz), 2), -F * w);
}

}  // namespace roadvib::sem
