// Consistent nodal forces of a uniform pressure over a rectangle of the surface (MovingTyreLoads::add_patch).
// Independent checks: the GLL Lagrange basis of order N reproduces every polynomial of degree <= N per
// direction, so for exact integration sum_i f_i X(x_i) Y(y_i) = -p \int\int X Y dx dy for all monomials
// X = ((x - xc)/s)^j, Y = ((y - yc)/s)^k, j, k <= N (closed-form integrals): the sum (j = k = 0) is the force,
// j + k = 1 the centroid, and the higher moments fail for any rule not exact to degree N. Cases: a patch
// inside one element, straddling 2 and 4 elements, and several elements of a non-uniform grid, orders 1..5.
// And a patch that is exactly one element gets f_ab = -F w_a w_b / 4 (the GLL weight w_a is the integral
// of l_a over [-1, 1]).
#include <cmath>
#include <gtest/gtest.h>

#include "load_boxes.hpp"
#include "roadvib/sem/moving_load.hpp"

using namespace roadvib;
using namespace roadvib::sem;

namespace {

struct Rect {
  const char* name;
  double x0, x1, y0, y1;
};

/// \int_a^b ((x - c) / s)^j dx.
double monomial_integral(double a, double b, double c, double s, int j) {
  return s / (j + 1) * (std::pow((b - c) / s, j + 1) - std::pow((a - c) / s, j + 1));
}

void check_moments(const ElasticBox& box, const Rect& r, double F) {
  SCOPED_TRACE(::testing::Message() << r.name << ", order " << box.grid().order);
  const MovingTyreLoads loads(box, test::make_forces({0, 1}, {{0, 0}}, {0}, {{0, 0}}));
  std::vector<std::pair<std::size_t, double>> out;
  loads.add_patch(r.x0, r.x1, r.y0, r.y1, F, out);
  const auto f = test::locate(box, out);
  ASSERT_FALSE(f.empty());
  const double xc = 0.5 * (r.x0 + r.x1), yc = 0.5 * (r.y0 + r.y1), p = F / ((r.x1 - r.x0) * (r.y1 - r.y0));
  double sum = 0, mx = 0, my = 0;
  for (const auto& s : f) {
    ASSERT_TRUE(s.on_top_z);
    sum += s.fz_N, mx += s.fz_N * s.x_m, my += s.fz_N * s.y_m;
  }
  EXPECT_NEAR(sum, -F, 1e-12 * F) << "total force";
  EXPECT_NEAR(mx, -F * xc, 1e-12 * std::abs(F * xc)) << "first moment in x";
  EXPECT_NEAR(my, -F * yc, 1e-12 * std::abs(F * yc)) << "first moment in y";
  const int n = box.grid().order;
  const double scale = 1.0;  // m; nodes involved lie within about one element (<= 1.3 m) of the centre
  for (int j = 0; j <= n; ++j)
    for (int k = 0; k <= n; ++k) {
      double m = 0;
      for (const auto& s : f) m += s.fz_N * std::pow((s.x_m - xc) / scale, j) * std::pow((s.y_m - yc) / scale, k);
      const double exact = -p * monomial_integral(r.x0, r.x1, xc, scale, j) * monomial_integral(r.y0, r.y1, yc, scale, k);
      EXPECT_NEAR(m, exact, 1e-12 * F) << "moment x^" << j << " y^" << k;
    }
}

}  // namespace

TEST(SemPatchForces, MomentsExactOnUniformGrid) {
  const std::vector<Rect> cases = {{"inside one element", 0.30, 0.50, 0.425, 0.675},
                                   {"straddling 2 elements", 0.95, 1.15, 0.375, 0.625},
                                   {"straddling 4 elements", -1.03, -0.83, 0.895, 1.145}};
  for (int order = 1; order <= 5; ++order) {
    const auto box = test::make_box(order, {-2, -1, 0, 1, 2}, {-2, -1, 0, 1, 2});
    for (const auto& r : cases) check_moments(box, r, 23456.7);
  }
}

TEST(SemPatchForces, MomentsExactOnNonUniformGrid) {
  const std::vector<Rect> cases = {{"across 4 x 3 unequal elements", -0.3, 0.5, -0.1, 0.3},
                                   {"one edge on an element edge", 0.15, 0.35, 0.05, 0.30},
                                   {"straddling 2 x 3 unequal elements", 1.6, 1.8, 0.0, 0.25}};
  for (int order = 1; order <= 5; ++order) {
    const auto box =
        test::make_box(order, {-2, -1.3, -0.2, 0.15, 0.4, 1.7, 2}, {-1.5, -0.35, 0.05, 0.12, 0.9, 1.5}, {-2, -0.7, 0});
    for (const auto& r : cases) check_moments(box, r, 5000.0);
  }
}

TEST(SemPatchForces, WholeElementGivesGllWeights) {
  for (int order = 1; order <= 5; ++order) {
    SCOPED_TRACE(::testing::Message() << "order " << order);
    const auto box = test::make_box(order, {-2, -1, 0, 1.5, 2}, {-2, -1, 0, 0.8, 2});
    const MovingTyreLoads loads(box, test::make_forces({0, 1}, {{0, 0}}, {0}, {{0, 0}}));
    std::vector<std::pair<std::size_t, double>> out;
    const double F = 1000;
    loads.add_patch(0, 1.5, 0, 0.8, F, out);
    const auto& g = box.grid();
    const auto n = std::size_t(order);
    ASSERT_EQ(out.size(), (n + 1) * (n + 1));
    for (std::size_t b = 0; b <= n; ++b)
      for (std::size_t a = 0; a <= n; ++a) {
        const std::size_t dof = ElasticBox::dof(g.node(2 * n + a, 2 * n + b, g.nzn() - 1), 2);
        double f = 0;
        for (const auto& [d, v] : out)
          if (d == dof) f += v;
        EXPECT_NEAR(f, -F * box.gll().w[a] * box.gll().w[b] / 4, 1e-13 * F) << "node (" << a << ", " << b << ")";
      }
  }
}

TEST(SemPatchForces, APatchIsTheSumOfItsAxisWeightsTimesNodeLineLoads) {
  // The Green's functions' load classes rest on this split: the patch's nodal forces are, node line by node
  // line along x, axis_load_weights (along x) times add_node_line_forces (the patch's shape across y), for a
  // patch inside one element and one straddling an edge, orders 2 to 5.
  for (int order = 2; order <= 5; ++order)
    for (const auto& [x0, x1] : {std::pair{0.31, 0.52}, std::pair{0.9, 1.12}}) {
      SCOPED_TRACE(::testing::Message() << "order " << order << ", x " << x0 << ".." << x1);
      const auto box = test::make_box(order, {0.0, 1.0, 2.0}, {0.0, 0.8, 1.6});
      std::vector<std::pair<std::size_t, double>> patch, split;
      add_patch_forces(box, x0, x1, 0.5, 0.75, 7e3, patch);
      for (const auto& [ix, w] : axis_load_weights(box.grid().x_m, box.gll(), x0, x1))
        add_node_line_forces(box, ix, 0.5, 0.75, 7e3 * w, split);
      std::vector<double> a(box.n_dofs(), 0.0), b(box.n_dofs(), 0.0);
      for (const auto& [d, v] : patch) a[d] += v;
      for (const auto& [d, v] : split) b[d] += v;
      double largest = 0;
      for (std::size_t d = 0; d < a.size(); ++d) {
        EXPECT_NEAR(a[d], b[d], 1e-12 * 7e3) << "dof " << d;
        largest = std::max(largest, std::abs(a[d]));
      }
      EXPECT_GT(largest, 100.0);
    }
}
