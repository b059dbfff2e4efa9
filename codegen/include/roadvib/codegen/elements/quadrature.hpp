// Quadrature rules on the reference elements, exact (GiNaC) where a closed form exists:
//   line: Gauss-Legendre with 1 to 3 points (degree 1, 3, 5);
//   triangle: centroid (degree 1), 3 interior points (1/6, 1/6) (degree 2, Strang & Fix 1973 table 4.1),
//             Radon's 7-point rule with sqrt(15) (degree 5, Stroud 1971 T2:5-1);
//   tetrahedron: centroid (degree 1), 4 points (5 -+ sqrt 5)/20 (degree 2, Keast 1986 / Stroud T3:2-1),
//             the 14-point positive rule of degree 5 (Walkington 2000, "Quadrature on simplices of
//             arbitrary dimension"; Keast 1986 rule 6 values, given in doubles);
//   beyond degree 5 on triangles and tetrahedra: collapsed Gauss-Legendre products (Stroud 1971, 2.7; the
//             exact rationals of the axes' doubles), positive weights, n^2 or n^3 points for
//             n = ceil((degree + dim) / 2);
//   wedge = triangle x line, quadrilateral = line^2, hexahedron = line^3.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "roadvib/codegen/elements/element_def.hpp"

namespace roadvib::codegen::elements {

struct Rule {
  int degree = 0;                              ///< see QuadratureRule::degree in element_kernel.hpp
  std::vector<std::vector<GiNaC::ex>> points;  ///< reference coordinates per point
  std::vector<GiNaC::ex> weights;
};

/// Polynomial degree needed for the integrand p on a family, as a pair: for simplices (total, 0); for
/// the hexahedron and quadrilateral (max per variable, 0); for the wedge (total in xi, eta; in zeta).
std::pair<int, int> degree_of(Family f, const GiNaC::ex& p);
/// The cheapest rule of the library exact for that degree pair; throws std::runtime_error if none.
Rule rule_for(Family f, std::pair<int, int> degree);
/// Exact integral of a polynomial over the reference element (monomial closed forms).
GiNaC::ex integrate_exact(Family f, const GiNaC::ex& p);

}  // namespace roadvib::codegen::elements
