// Symbolic definition of a finite element for the kernel generator (elements/kernels.cpp describes them):
// its reference family, reference nodes and shape functions as GiNaC expressions of the reference
// coordinates xi(0..dim-1).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace roadvib::codegen::elements {

enum class Family { triangle, quadrilateral, tetrahedron, wedge, hexahedron };

/// Dimension of the reference element of a family (2 for faces, 3 for volumes).
int family_dim(Family f);
/// The reference coordinate symbols xi, eta, zeta (the same three symbols for every element).
const GiNaC::symbol& xi(int k);

struct ElementDef {
  std::string name;                            ///< C++ name and Shape enumerator: tet4, ...
  std::string description;                     ///< one line, printed in the generated file
  Family family = Family::tetrahedron;
  int order = 1;                               ///< polynomial order p
  std::vector<std::vector<GiNaC::ex>> nodes;   ///< reference nodes (exact), VTK order
  std::vector<GiNaC::ex> N;                    ///< shape functions, same order
  bool lumped = false;                         ///< offer row-sum lumping (mass or dashpot)
  /// Mass lumping by nodal quadrature (empty: none): the weights of a rule whose points are the nodes,
  /// on the reference measure. The generator checks that they are positive, sum to the measure, integrate
  /// every shape function exactly (w_a = integral of N_a) and every polynomial of total degree 2 order - 1
  /// (on wedges: that degree in (xi, eta) and in zeta; the conditions of Geevers, Mulder & van der Vegt 2018
  /// for optimal convergence), and emits
  /// mass_nodal: m_a = rho w_a |det J(node a)|.
  std::vector<GiNaC::ex> nodal_weights;
};

/// Writes the kernels of all elements into --out-dir: NAME.cpp each, element_kernels.hpp, registry.cpp.
/// Checks every definition first (Kronecker delta at the nodes, partition of unity, quadrature exactness
/// on the reference element) and writes nothing if one fails. Returns the exit status.
int generate_main(int argc, char** argv, const std::vector<ElementDef>& elements);

}  // namespace roadvib::codegen::elements
