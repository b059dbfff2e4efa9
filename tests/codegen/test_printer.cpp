// The C++ printer (printer.hpp): its rules (no bare Pi, sqrt not pow(x,0.5), integer
// powers by multiplication, exact rationals, named parameters) and common-subexpression elimination
// that is independent of GiNaC's memory-address term order.
#include <gtest/gtest.h>

#include "roadvib/codegen/printer.hpp"

namespace {

using GiNaC::ex;
using roadvib::codegen::CsePrinter;

struct Fixture {
  GiNaC::realsymbol x{"x"}, y{"y"}, k{"k_N_m"};
  std::map<ex, std::string, GiNaC::ex_is_less> names{{x, "x"}, {y, "y"}, {k, "k_N_m"}};
  std::string print1(const ex& e) {
    CsePrinter p(names);
    p.analyze({e});
    std::string s = p.print(e);
    for (const auto& t : p.temps()) s = t + " " + s;
    return s;
  }
};

TEST(Printer, Rules) {
  Fixture f;
  EXPECT_EQ(f.print1(GiNaC::sqrt(f.x)), "std::sqrt(x)");
  EXPECT_EQ(f.print1(GiNaC::pow(f.x, 2)), "sq(x)");
  EXPECT_EQ(f.print1(GiNaC::pow(f.x, 3)), "cube(x)");
  EXPECT_EQ(f.print1(GiNaC::pow(f.x, 5)), "ipow(x, 5)");
  EXPECT_EQ(f.print1(1 / f.x), "1.0/x");
  EXPECT_EQ(f.print1(f.y / GiNaC::pow(f.x, 2)), "y/sq(x)");
  EXPECT_EQ(f.print1(ex(GiNaC::numeric(1, 2))), "(1.0/2.0)");
  EXPECT_EQ(f.print1(f.x / 2), "x/2.0");
  EXPECT_EQ(f.print1(GiNaC::Pi * f.x), "std::numbers::pi*x");
  EXPECT_EQ(f.print1(3 * f.k), "3.0*k_N_m");
  EXPECT_EQ(f.print1(f.x - f.y), "x - y");
  EXPECT_EQ(f.print1(-f.x), "-x");
  EXPECT_EQ(f.print1(ex(0.25) * f.x), "0.25*x");
  EXPECT_EQ(f.print1((f.x + f.y) * f.k), "(x + y)*k_N_m");
  EXPECT_EQ(roadvib::codegen::shortest_double(9.81), "9.81");
  EXPECT_EQ(roadvib::codegen::shortest_double(-15.0), "-15.0");
  EXPECT_EQ(roadvib::codegen::shortest_double(30.0 / 3.6), "8.333333333333334");
}

TEST(Printer, RepeatedSubtreeBecomesOneTemporary) {
  Fixture f;
  const ex s = GiNaC::sin(f.x + f.y);
  CsePrinter p(f.names);
  const std::vector<ex> outs = {s * f.k, s + f.x};
  p.analyze(outs);
  const std::string a = p.print(outs[0]), b = p.print(outs[1]);
  ASSERT_EQ(p.temps().size(), 1u);
  EXPECT_EQ(p.temps()[0], "const double t0 = std::sin(x + y);");
  EXPECT_EQ(a, "k_N_m*t0");
  EXPECT_EQ(b, "t0 + x");
  // Operations: temp (1 add + 1 call) + 1 mul + 1 add.
  EXPECT_EQ(p.operations(), 4);
}

// The same expressions built with symbols created in the opposite order (hence another GiNaC term
// order) print identically.
TEST(Printer, IndependentOfSymbolCreationOrder) {
  auto build = [](bool reverse) {
    std::vector<GiNaC::realsymbol> s;
    const char* n[] = {"a", "b", "c", "d"};
    if (reverse) {
      for (int i = 3; i >= 0; --i) s.emplace_back(n[i]);
      std::reverse(s.begin(), s.end());
    } else {
      for (int i = 0; i < 4; ++i) s.emplace_back(n[i]);
    }
    std::map<ex, std::string, GiNaC::ex_is_less> names;
    for (int i = 0; i < 4; ++i) names[s[i]] = n[i];
    const ex e1 = GiNaC::pow(s[0] + s[1] * s[2] - s[3], 2) * GiNaC::cos(s[0] * s[3]) + s[2] / (s[1] + s[0]);
    const ex e2 = GiNaC::cos(s[3] * s[0]) * (s[1] - s[2]) + GiNaC::sqrt(s[1] + s[0]);
    CsePrinter p(names);
    p.analyze({e1, e2});
    std::string out = p.print(e1) + "\n" + p.print(e2) + "\n";
    for (const auto& t : p.temps()) out += t + "\n";
    return out;
  };
  const std::string a = build(false), b = build(true);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("t0"), std::string::npos) << a;  // cos(a d) and (a + b) are shared
}

TEST(Printer, UnknownSymbolIsAnError) {
  Fixture f;
  GiNaC::realsymbol z("z");
  CsePrinter p(f.names);
  EXPECT_THROW(p.analyze({f.x + z}), std::runtime_error);
}

}  // namespace
