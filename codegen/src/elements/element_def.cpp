// Reference coordinate symbols and family dimensions (element_def.hpp).
#include "roadvib/codegen/elements/element_def.hpp"

namespace roadvib::codegen::elements {

int family_dim(Family f) { return f == Family::triangle || f == Family::quadrilateral ? 2 : 3; }

const GiNaC::symbol& xi(int k) {
  static const GiNaC::symbol s[3] = {GiNaC::symbol("xi0"), GiNaC::symbol("xi1"), GiNaC::symbol("xi2")};
  return s[k];
}

}  // namespace roadvib::codegen::elements
