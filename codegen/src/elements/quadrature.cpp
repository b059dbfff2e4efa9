// Quadrature rules and exact monomial integrals on the reference elements (quadrature.hpp).
#include "roadvib/codegen/elements/quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace roadvib::codegen::elements {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// The terms of an expanded polynomial.
std::vector<ex> terms(const ex& p) {
  const ex e = p.expand();
  std::vector<ex> t;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) t.push_back(e.op(i));
  } else if (!e.is_zero()) {
    t.push_back(e);
  }
  return t;
}

struct Line {
  int degree;
  std::vector<ex> x, w;
};

// Gauss-Legendre on [-1, 1] (Abramowitz & Stegun 25.4.29).
Line gauss(int n) {
  const ex s3 = GiNaC::sqrt(ex(3)), s35 = GiNaC::sqrt(ex(numeric(3, 5)));
  switch (n) {
    case 1: return {1, {0}, {2}};
    case 2: return {3, {-1 / s3, 1 / s3}, {1, 1}};
    case 3: return {5, {-s35, 0, s35}, {numeric(5, 9), numeric(8, 9), numeric(5, 9)}};
    default: throw std::runtime_error("quadrature: no Gauss rule with " + std::to_string(n) + " points");
  }
}

Line gauss_for(int degree) {
  for (int n = 1; n <= 3; ++n)
    if (2 * n - 1 >= degree) return gauss(n);
  throw std::runtime_error("quadrature: no Gauss rule of degree " + std::to_string(degree));
}

// The exact rational value of a double (its binary fraction m 2^e): arithmetic on such points stays exact,
// so that the generated constants do not depend on the order in which GiNaC sums floating-point terms.
ex exact_binary(double x) {
  int e = 0;
  const double f = std::frexp(x, &e);  // x = f 2^e, 0.5 <= |f| < 1
  const auto m = static_cast<long long>(std::ldexp(f, 53));
  return numeric(m) * GiNaC::pow(numeric(2), e - 53);
}

// Gauss-Legendre with n points on [0, 1], in long double: the roots of P_n by Newton's iteration from
// Tricomi's estimate cos(pi (k - 1/4) / (n + 1/2)), weights 2 / ((1 - x^2) P_n'(x)^2) (Abramowitz & Stegun
// 25.4.29), mapped from [-1, 1]. Accurate to the last bits of a double.
Line gauss_unit_numeric(int n) {
  Line l;
  l.degree = 2 * n - 1;
  for (int k = 1; k <= n; ++k) {
    long double x = std::cos(std::numbers::pi_v<long double> * (k - 0.25L) / (n + 0.5L)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      long double p0 = 1, p1 = x;
      for (int m = 2; m <= n; ++m) {
        const long double p2 = ((2 * m - 1) * x * p1 - (m - 1) * p0) / m;
        p0 = p1, p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const long double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-19L) break;
    }
    const long double w = 2 / ((1 - x * x) * dp * dp);
    l.x.push_back(exact_binary(static_cast<double>((1 - x) / 2)));  // ascending on [0, 1]
    l.w.push_back(exact_binary(static_cast<double>(w / 2)));
  }
  return l;
}

// Collapsed (Stroud's conical product) rules for the simplices beyond the closed forms: the unit square or
// cube mapped onto the simplex, x = u, y = (1 - u) v (, z = (1 - u)(1 - v) w), Jacobian (1 - u) (, (1 - u)^2
// (1 - v)), Gauss-Legendre on each axis (Stroud 1971, section 2.7). A polynomial of total degree d becomes
// one of degree d + dim - 1 in u, so n = ceil((d + dim) / 2) points per axis are exact; weights positive.
// The points and weights are the exact rationals of the axes' doubles.
Rule collapsed_simplex(int dim, int degree) {
  const int n = (degree + dim + 1) / 2;
  const Line g = gauss_unit_numeric(n);
  Rule r;
  r.degree = 2 * n - dim;
  for (std::size_t i = 0; i < g.x.size(); ++i)
    for (std::size_t j = 0; j < g.x.size(); ++j) {
      const ex u = g.x[i], v = g.x[j];
      if (dim == 2) {
        r.points.push_back({u, (1 - u) * v});
        r.weights.push_back(g.w[i] * g.w[j] * (1 - u));
        continue;
      }
      for (std::size_t k = 0; k < g.x.size(); ++k) {
        const ex w = g.x[k];
        r.points.push_back({u, (1 - u) * v, (1 - u) * (1 - v) * w});
        r.weights.push_back(g.w[i] * g.w[j] * g.w[k] * (1 - u) * (1 - u) * (1 - v));
      }
    }
  for (auto& p : r.points)
    for (auto& x : p) x = x.expand();
  for (auto& w : r.weights) w = w.expand();
  return r;
}

Rule triangle(int degree) {
  Rule r;
  if (degree <= 1) {
    r.degree = 1;
    r.points = {{numeric(1, 3), numeric(1, 3)}};
    r.weights = {numeric(1, 2)};
  } else if (degree <= 2) {
    r.degree = 2;
    const ex a = numeric(1, 6), b = numeric(2, 3);
    r.points = {{a, a}, {b, a}, {a, b}};
    r.weights = {a, a, a};
  } else if (degree <= 5) {
    // Radon (1948), Stroud T2:5-1; weights scaled to the area 1/2.
    r.degree = 5;
    const ex s = GiNaC::sqrt(ex(15));
    const ex a1 = (6 - s) / 21, a2 = (6 + s) / 21;
    const ex w1 = (155 - s) / 2400, w2 = (155 + s) / 2400;
    r.points = {{numeric(1, 3), numeric(1, 3)}, {a1, a1}, {1 - 2 * a1, a1}, {a1, 1 - 2 * a1},
                {a2, a2}, {1 - 2 * a2, a2}, {a2, 1 - 2 * a2}};
    r.weights = {numeric(9, 80), w1, w1, w1, w2, w2, w2};
  } else {
    return collapsed_simplex(2, degree);
  }
  return r;
}

// The points of a fully symmetric orbit in barycentric coordinates (l0, l1, l2, l3) of the tetrahedron,
// as (xi, eta, zeta) = (l1, l2, l3).
void tet_orbit(Rule& r, const std::vector<std::vector<ex>>& bary, const ex& w) {
  for (const auto& l : bary) {
    r.points.push_back({l[1], l[2], l[3]});
    r.weights.push_back(w);
  }
}

Rule tetrahedron(int degree) {
  Rule r;
  if (degree <= 1) {
    r.degree = 1;
    r.points = {{numeric(1, 4), numeric(1, 4), numeric(1, 4)}};
    r.weights = {numeric(1, 6)};
  } else if (degree <= 2) {
    r.degree = 2;
    const ex a = (5 - GiNaC::sqrt(ex(5))) / 20, b = 1 - 3 * a;
    tet_orbit(r, {{b, a, a, a}, {a, b, a, a}, {a, a, b, a}, {a, a, a, b}}, numeric(1, 24));
  } else if (degree <= 5) {
    // 14 points, positive weights, degree 5 (Walkington 2000 / Keast 1986); volume 1/6.
    r.degree = 5;
    for (const auto& [a, w] : {std::pair{0.0927352503108912264023284, 0.01224884051939365826},
                               std::pair{0.3108859192633006097581474, 0.01878132095300264180}}) {
      const ex A = numeric(a), B = numeric(1.0 - 3.0 * a);
      tet_orbit(r, {{B, A, A, A}, {A, B, A, A}, {A, A, B, A}, {A, A, A, B}}, numeric(w));
    }
    const ex b = numeric(0.0455037041256496469759964), c = numeric(0.5 - 0.0455037041256496469759964);
    tet_orbit(r, {{b, b, c, c}, {b, c, b, c}, {b, c, c, b}, {c, b, b, c}, {c, b, c, b}, {c, c, b, b}},
              numeric(0.00709100346284691107));
  } else {
    return collapsed_simplex(3, degree);
  }
  return r;
}

numeric factorial(int n) { return GiNaC::factorial(numeric(n)); }

}  // namespace

std::pair<int, int> degree_of(Family f, const ex& p) {
  int d0 = 0, d1 = 0;
  for (const ex& t : terms(p)) {
    const int a = t.degree(xi(0)), b = t.degree(xi(1)), c = family_dim(f) == 3 ? t.degree(xi(2)) : 0;
    switch (f) {
      case Family::triangle:
      case Family::tetrahedron: d0 = std::max(d0, a + b + c); break;
      case Family::quadrilateral:
      case Family::hexahedron: d0 = std::max({d0, a, b, c}); break;
      case Family::wedge:
        d0 = std::max(d0, a + b);
        d1 = std::max(d1, c);
        break;
    }
  }
  return {d0, d1};
}

Rule rule_for(Family f, std::pair<int, int> degree) {
  switch (f) {
    case Family::triangle: return triangle(degree.first);
    case Family::tetrahedron: return tetrahedron(degree.first);
    case Family::quadrilateral:
    case Family::hexahedron: {
      const Line g = gauss_for(degree.first);
      const int d = family_dim(f);
      Rule r;
      r.degree = g.degree;
      const std::size_t n = g.x.size();
      // xi varies fastest.
      for (std::size_t k = 0; k < (d == 3 ? n : 1); ++k)
        for (std::size_t j = 0; j < n; ++j)
          for (std::size_t i = 0; i < n; ++i) {
            if (d == 3) {
              r.points.push_back({g.x[i], g.x[j], g.x[k]});
              r.weights.push_back(g.w[i] * g.w[j] * g.w[k]);
            } else {
              r.points.push_back({g.x[i], g.x[j]});
              r.weights.push_back(g.w[i] * g.w[j]);
            }
          }
      return r;
    }
    case Family::wedge: {
      const Rule t = triangle(degree.first);
      const Line g = gauss_for(degree.second);
      Rule r;
      r.degree = std::min(t.degree, g.degree);
      for (std::size_t k = 0; k < g.x.size(); ++k)
        for (std::size_t q = 0; q < t.points.size(); ++q) {
          r.points.push_back({t.points[q][0], t.points[q][1], g.x[k]});
          r.weights.push_back(t.weights[q] * g.w[k]);
        }
      return r;
    }
  }
  throw std::runtime_error("quadrature: unknown family");
}

// Monomial integrals: simplex x^a y^b (z^c) -> a! b! c! / (a + b + c + d)! (Stroud 1971, eq. 2.2-4);
// [-1, 1]: x^a -> 2 / (a + 1) for even a, 0 for odd a.
ex integrate_exact(Family f, const ex& p) {
  auto line = [](int a) { return a % 2 ? numeric(0) : numeric(2, a + 1); };
  ex sum = 0;
  for (const ex& t : terms(p)) {
    const int a = t.degree(xi(0)), b = t.degree(xi(1)), c = family_dim(f) == 3 ? t.degree(xi(2)) : 0;
    ex coeff = t.coeff(xi(0), a).coeff(xi(1), b);
    if (family_dim(f) == 3) coeff = coeff.coeff(xi(2), c);
    numeric m;
    switch (f) {
      case Family::triangle: m = factorial(a) * factorial(b) / factorial(a + b + 2); break;
      case Family::tetrahedron: m = factorial(a) * factorial(b) * factorial(c) / factorial(a + b + c + 3); break;
      case Family::quadrilateral: m = line(a) * line(b); break;
      case Family::hexahedron: m = line(a) * line(b) * line(c); break;
      case Family::wedge: m = factorial(a) * factorial(b) / factorial(a + b + 2) * line(c); break;
    }
    sum += coeff * m;
  }
  return sum;
}

}  // namespace roadvib::codegen::elements
