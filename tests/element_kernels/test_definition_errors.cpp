// The generator's checks of an element definition (kernel_emit.hpp check_definition): a correct
// definition passes; a wrong shape function, a misplaced node or a missing function is reported by name.
#include <gtest/gtest.h>

#include "roadvib/codegen/elements/kernel_emit.hpp"

namespace {

using namespace roadvib::codegen::elements;
using GiNaC::ex;

ElementDef tri3() {
  return {"tri3", "test triangle", Family::triangle, 1, {{0, 0}, {1, 0}, {0, 1}}, {1 - xi(0) - xi(1), xi(0), xi(1)}, true, {}};
}

bool mentions(const std::vector<std::string>& errors, const std::string& what) {
  for (const auto& e : errors)
    if (e.find(what) != std::string::npos) return true;
  return false;
}

TEST(FemDefinition, CorrectDefinitionPasses) { EXPECT_TRUE(check_definition(tri3()).empty()); }

TEST(FemDefinition, WrongShapeFunctionIsReported) {
  auto e = tri3();
  e.N[1] = xi(0) * xi(0);  // still 1 at node 1 and 0 at the others, but no partition of unity
  const auto err = check_definition(e);
  EXPECT_TRUE(mentions(err, "element tri3: the shape functions do not sum to 1"));
}

TEST(FemDefinition, MisplacedNodeIsReported) {
  auto e = tri3();
  e.nodes[2] = {0, ex(GiNaC::numeric(1, 2))};
  const auto err = check_definition(e);
  EXPECT_TRUE(mentions(err, "N2 at node 2 is not 1"));
}

TEST(FemDefinition, MissingShapeFunctionIsReported) {
  auto e = tri3();
  e.N.pop_back();
  EXPECT_TRUE(mentions(check_definition(e), "the numbers of shape functions and nodes differ"));
}

}  // namespace
