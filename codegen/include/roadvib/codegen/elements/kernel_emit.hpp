// Writes the C++ of the element kernels (runtime/include/roadvib/fem/element_kernel.hpp) from symbolic
// element definitions: per element one source file with its tables and CSE-printed, unrolled functions
// (J, det J, adj J, gradients and the element matrices per quadrature point), plus a shared header and
// the registry element_kernel(Shape).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "roadvib/codegen/elements/element_def.hpp"

namespace roadvib::codegen::elements {

struct KernelCode {
  std::string source;                               ///< NAME.cpp
  long operations = 0;                              ///< arithmetic after CSE, all functions
  std::map<std::string, long> operations_by_function;
  int stiffness_points = 0, mass_points = 0;
};

/// Problems of a definition (empty: none): node/shape counts, Kronecker delta, partition of unity,
/// a quadrature rule that is not exact on the reference element.
std::vector<std::string> check_definition(const ElementDef& e);

/// Above unroll_limit (upper-triangle stiffness entries x stiffness points) the B^T D B accumulation is
/// a node-pair loop over the generated gradients instead of unrolled code; J, adj J and the gradients
/// stay unrolled. Measured with bench_element_kernels (one build per limit): the loop is faster for tet10,
/// wedge6 and hex8 (1.3-1.5x) and compiles faster; full unrolling wins only for tet4 (78 x 1 entries,
/// 2-3x); unrolled wedge15 (1035 x 21) is very costly to compile. Hence 500: tet4 only.
inline constexpr long kDefaultUnrollLimit = 500;
KernelCode emit_kernel(const ElementDef& e, const std::string& banner, long unroll_limit = kDefaultUnrollLimit);
/// element_kernels.hpp (declarations of the kernel objects) and registry.cpp (element_kernel()).
std::string emit_header(const std::vector<ElementDef>& all, const std::string& banner);
std::string emit_registry(const std::vector<ElementDef>& all, const std::string& banner);

}  // namespace roadvib::codegen::elements
