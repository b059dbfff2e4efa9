// The contract between the generated finite element kernels (elements/kernels.cpp -> library
// roadvib_element_kernels, see cmake/RoadvibElementKernels.cmake) and the ground step. No GiNaC here.
//
// Reference elements and node orders are VTK's (mesher/include/roadvib/mesh/ground_mesh.hpp):
//   tet4, tet10   xi in the unit simplex, corners (0,0,0) (1,0,0) (0,1,0) (0,0,1), tet10 mid-edges 01 12 02 03 13 23;
//   wedge6/15     (xi, eta) in the unit triangle, zeta in [-1, 1]; corners 0-2 at zeta = -1, 3-5 at zeta = +1,
//                 wedge15 mid-edges 01 12 20 34 45 53 03 14 25;
//   hex8          [-1, 1]^3, 0-3 at zeta = -1 counter-clockwise, 4-7 above them;
//   tri3/tri6     the unit triangle, tri6 mid-edges 01 12 20; quad4/quad8 [-1, 1]^2, quad8 mid-edges 01 12 23 30;
//   tet15         tet10's nodes, then the face centroids of faces 013 123 203 021 (the mesh's local faces),
//                 then the centroid: the mass-lumped P2+ tetrahedron (P2 with face and interior bubbles);
//   tri7          tri6's nodes, then the centroid: the mass-lumped P2+ triangle (P2 with the bubble), tet15's face;
//   wedge21       tri7 x the 3 Gauss-Lobatto-Legendre points in zeta: wedge15's nodes, the bottom and top
//                 centroids, the centres of the quadrilateral faces 0143, 1254, 2035, the centroid.
// A volume element whose nodes follow these orders in physical space has det J > 0.
//
// Arrays: nodal coordinates X[3a + i] (node a, direction i); element matrices 3n x 3n, row-major,
// degree of freedom 3a + i; every kernel writes all of its output (no accumulation).
#pragma once

namespace roadvib::fem {

enum class Shape { tet4, tet10, wedge6, wedge15, hex8, tri3, tri6, quad4, quad8, tet15, tri7, wedge21 };
inline constexpr Shape kAllShapes[] = {Shape::tet4,  Shape::tet10, Shape::wedge6, Shape::wedge15,
                                       Shape::hex8,  Shape::tri3,  Shape::tri6,   Shape::quad4,
                                       Shape::quad8, Shape::tet15, Shape::tri7,   Shape::wedge21};

/// A quadrature rule on the reference element: xi[q * dim + k], weights w[q] (they sum to the reference
/// measure: 1/6, 1, 8, 1/2, 4 for tetrahedron, wedge, hexahedron, triangle, quadrilateral).
/// degree: the rule integrates every polynomial of that degree exactly (total degree on simplices, per
/// variable on hexahedra and quadrilaterals, total in (xi, eta) and per zeta on wedges).
struct QuadratureRule {
  int n_points = 0;
  int degree = 0;
  const double* xi = nullptr;
  const double* w = nullptr;
};

struct ElementKernel {
  Shape shape;
  const char* name;         ///< "tet4", ...
  int dim;                  ///< 3 volume element, 2 face element (embedded in 3D)
  int n_nodes;
  int order;                ///< polynomial order p of the complete polynomials the shape functions span (1 or 2)
  const double* nodes_xi;   ///< reference nodes, n_nodes x dim
  const double* centre;     ///< centroid of the reference element, dim values
  /// Rules exact on affine (straight-sided, flat) elements: stiffness for dN_a dN_b, mass for N_a N_b.
  /// Curved elements are integrated by the same rules (not exact there). Faces use mass_rule only.
  QuadratureRule stiffness_rule, mass_rule;

  void (*shape_values)(const double* xi, double* N);      ///< N[a]
  void (*shape_gradients)(const double* xi, double* dN);  ///< dN[a * dim + k] = dN_a / dxi_k
  /// Whether xi lies in the reference element with each of its bounding inequalities relaxed by tol:
  /// simplices xi_k >= -tol and sum_k xi_k <= 1 + tol; wedges the triangle's and |zeta| <= 1 + tol;
  /// quadrilaterals and hexahedra |xi_k| <= 1 + tol.
  bool (*contains)(const double* xi, double tol);

  // Volume elements (null for faces).
  /// Isotropic linear elastic stiffness K = sum_q w |det J| B^T D B (Lame lambda, mu in Pa), 3n x 3n.
  void (*stiffness)(const double* X, double lambda_Pa, double mu_Pa, double* Ke);
  /// Consistent mass M = rho sum_q w |det J| N_a N_b I3, 3n x 3n.
  void (*mass)(const double* X, double rho_kg_m3, double* Me);
  /// Row-sum lumped mass per node (the same for x, y, z), ml[n_nodes]; null where row-sum lumping is
  /// not positive: tet10 (vertex masses -rho V/20), wedge15.
  void (*mass_lumped)(const double* X, double rho_kg_m3, double* ml);
  /// Mass lumped by the nodal quadrature (tet15, wedge21): ml[a] = rho w_a |det J(node a)|, positive, summing to
  /// rho V on an affine element, with the optimal convergence of the consistent mass (Geevers, Mulder and
  /// van der Vegt, SIAM J. Sci. Comput. 40(5), A2830, 2018); null without a nodal rule.
  void (*mass_nodal)(const double* X, double rho_kg_m3, double* ml);
  /// The nodal rule's weights w_a on the reference element (tet15, tri7, wedge21), n_nodes values; null without one.
  const double* nodal_weights;
  /// det J at each point of mass_rule, det[mass_rule.n_points] (signed; volume = sum_q w_q det[q]).
  void (*jacobian_determinants)(const double* X, double* det);
  /// Signed volume sum_q w det J over mass_rule (negative for an inverted element) [m^3].
  double (*volume)(const double* X);

  // Face elements (null for volumes). The normal is dx/dxi x dx/deta (outward for corners counter-clockwise
  // seen from outside).
  /// Consistent nodal forces of a uniform traction t[3] (Pa): f[3a + i] = t_i integral N_a dA.
  void (*traction_load)(const double* X, const double* t_Pa, double* f);
  /// Lysmer-Kuhlemeyer dashpot C = integral N_a N_b [rho Cp n n^T + rho Cs (I - n n^T)] dA, 3n x 3n
  /// (rho Cp, rho Cs in kg/(m^2 s)); n is the normal at each quadrature point.
  void (*dashpot)(const double* X, double rho_cp, double rho_cs, double* Ce);
  /// Its row-sum lumped form, one 3x3 block per node, Cl[9a + 3i + j]; null for tri6 (zero corner blocks)
  /// and quad8 (negative corner blocks): there apply the consistent one (explicit as C v in either scheme).
  void (*dashpot_lumped)(const double* X, double rho_cp, double rho_cs, double* Cl);
  /// Area integral |dx/dxi x dx/deta| [m^2].
  double (*area)(const double* X);
};

/// The generated kernel of a shape (defined in the generated library roadvib_element_kernels).
const ElementKernel& element_kernel(Shape s);

}  // namespace roadvib::fem
