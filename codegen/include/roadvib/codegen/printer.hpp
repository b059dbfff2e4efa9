// A canonical C++ printer for GiNaC expressions with common-subexpression elimination.
//
// GiNaC's operand order follows memory addresses and it has no CSE (GiNaC 1.8), so:
// every subtree gets a canonical key (its structure printed with the operands of + and * sorted by
// their own keys); subtrees used more than once in the DAG of all outputs of one function are hoisted
// into `const double tN = ...;` temporaries, numbered in canonical traversal order. The result is
// byte-identical from run to run. Printing rules: integer powers as sq(x), cube(x) or ipow(x, n)
// (helpers emitted with the code), x^(1/2) as std::sqrt(x), rationals as exact literals (1.0/2.0),
// Pi as std::numbers::pi, symbols by the names given (parameters stay named).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace roadvib::codegen {

class CsePrinter {
 public:
  /// names: C++ name of every symbol that may occur.
  explicit CsePrinter(std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> names);

  /// First pass: register every output of the function (order matters only for numbering).
  void analyze(const std::vector<GiNaC::ex>& outputs);
  /// Second pass: the C++ expression of an output; the temporaries it needs are appended to temps().
  std::string print(const GiNaC::ex& e);

  const std::vector<std::string>& temps() const { return temps_; }
  /// Symbol names printed so far.
  const std::set<std::string>& used() const { return used_; }
  /// Arithmetic operations (+ - * /, unary minus, sq/cube/ipow steps, function calls) in temps and
  /// printed outputs; constant literals such as (1.0/2.0) are not counted.
  long operations() const { return ops_; }

 private:
  struct Printed {
    std::string s;
    int prec;  // 0 sum or negation, 1 product or quotient, 2 atom
  };
  struct Parts;
  const std::string& key(const GiNaC::ex& e);
  Parts decompose(const GiNaC::ex& e);
  Parts decompose_uncached(const GiNaC::ex& e);
  std::pair<bool, GiNaC::ex> normal_sum(const GiNaC::ex& a);
  std::pair<bool, GiNaC::ex> split_sign(const GiNaC::ex& e);
  std::vector<GiNaC::ex> children(const GiNaC::ex& e);
  void visit(const GiNaC::ex& e);
  Printed emit(const GiNaC::ex& e, bool allow_temp);
  std::string number(const GiNaC::numeric& n);

  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> names_;
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> keys_;
  std::map<GiNaC::ex, std::shared_ptr<Parts>, GiNaC::ex_is_less> parts_;
  std::map<std::string, int> uses_;
  std::map<std::string, std::string> temp_name_;
  std::vector<std::string> temps_;
  std::set<std::string> used_;
  long ops_ = 0;
};

/// The shortest decimal literal that reads back as exactly v (always with a "." or an exponent).
std::string shortest_double(double v);

/// C++ definitions of the helpers the printed code may call (sq, cube, ipow).
std::string printer_helpers();

}  // namespace roadvib::codegen
