// C++ emitter of the element kernels (kernel_emit.hpp). Per quadrature point the code is unrolled in
// stages, each stage one CSE block of printer.hpp in its own scope (so temporaries never collide):
//   J[3i + k] = dx_i/dxi_k = sum_a dN_a/dxi_k(xi_q) X[3a + i]  (the dN values at the point are constants),
//   adj J by cyclic cofactors, det J = sum_k J[k] adj[3k] (adj = det J * J^-1),
//   h[3a + i] = sum_k dN_a/dxi_k adj[3k + i] = det J * dN_a/dx_i,
//   K_(a i)(b j) += w/|det J| (lambda h_ai h_bj + mu h_aj h_bi + mu delta_ij h_a . h_b), unrolled up to
//   the unroll limit (kernel_emit.hpp), else as a node-pair loop over h,
// (isotropic B^T D B written per node pair; Hughes, "The Finite Element Method", 2000, section 2.9 and
// eq. 3.10.14 for the cofactor inverse), M_ab = rho sum_q w |det J_q| N_a N_b. Faces: the area vector
// a = dx/dxi x dx/deta per point, dA = |a| w, n = a/|a| (Lysmer & Kuhlemeyer 1969 dashpots per unit area).
// Every element also gets its reference centroid (exact monomial integrals, quadrature.hpp), the inside test
// of its reference element and, for volumes, det J at the mass rule's points.
#include "roadvib/codegen/elements/kernel_emit.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "roadvib/codegen/elements/quadrature.hpp"
#include "roadvib/codegen/printer.hpp"

namespace roadvib::codegen::elements {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::symbol;
using Names = std::map<ex, std::string, GiNaC::ex_is_less>;

std::string str(int i) { return std::to_string(i); }

// Symbols sym[k] printed as "NAME[k]".
class SymArray {
 public:
  SymArray(const std::string& name, int n, Names& names) {
    for (int k = 0; k < n; ++k) {
      s_.emplace_back(name + "[" + str(k) + "]");
      names[s_.back()] = name + "[" + str(k) + "]";
    }
  }
  const symbol& operator[](int k) const { return s_.at(static_cast<std::size_t>(k)); }

 private:
  std::vector<symbol> s_;
};

// A constant: exact if a rational of small terms, else the nearest double (the printer writes its shortest
// literal); rationals of large terms (at the binary points of the collapsed rules) are rounded once.
ex constant(const ex& v) {
  const ex e = v.expand();
  if (GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_rational()) {
    const numeric& r = GiNaC::ex_to<numeric>(e);
    const numeric big(1LL << 53);
    if (abs(r.numer()) < big && r.denom() < big) return e;
    return ex(numeric(r.to_double()));
  }
  const ex f = e.evalf();
  if (!GiNaC::is_a<numeric>(f) || !GiNaC::ex_to<numeric>(f).is_real())
    throw std::runtime_error("fem codegen: not a real constant: " + [&] {
      std::ostringstream s;
      s << v;
      return s.str();
    }());
  const double d = GiNaC::ex_to<numeric>(f).to_double();
  return d == 0.0 ? ex(0) : ex(numeric(d));
}

double to_double(const ex& v) { return GiNaC::ex_to<numeric>(v.evalf()).to_double(); }

ex at(const ex& f, const std::vector<ex>& pt) {
  GiNaC::exmap m;
  for (std::size_t k = 0; k < pt.size(); ++k) m[xi(static_cast<int>(k))] = pt[k];
  return constant(f.subs(m));
}

struct Out {
  std::string lhs, op;
  ex value;
};

// One CSE block in its own scope; returns its operation count.
long block(std::ostream& s, const std::string& ind, const Names& names, const std::vector<Out>& outs,
           std::set<std::string>* used = nullptr) {
  CsePrinter p(names);
  std::vector<ex> v;
  for (const auto& o : outs) v.push_back(o.value);
  p.analyze(v);
  std::vector<std::string> rhs;
  for (const auto& e : v) rhs.push_back(p.print(e));
  const bool scope = !p.temps().empty();
  const std::string in = scope ? ind + "  " : ind;
  if (scope) s << ind << "{\n";
  for (const auto& t : p.temps()) s << in << t << "\n";
  for (std::size_t i = 0; i < outs.size(); ++i) {
    if (outs[i].op == "+=" && outs[i].value.is_zero()) continue;
    s << in << outs[i].lhs << " " << outs[i].op << " " << rhs[i] << ";\n";
  }
  if (scope) s << ind << "}\n";
  if (used) *used = p.used();
  return p.operations();
}

std::string table(const std::string& name, const std::vector<double>& v) {
  std::ostringstream s;
  s << "constexpr double " << name << "[] = {";
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << (i % 6 == 0 ? "\n    " : "") << shortest_double(v[i]);
  s << "};\n";
  return s.str();
}

class Emitter {
 public:
  explicit Emitter(const ElementDef& e, long unroll_limit = kDefaultUnrollLimit)
      : e_(e),
        unroll_limit_(unroll_limit),
        n_(static_cast<int>(e.N.size())),
        dim_(family_dim(e.family)),
        X_("X", 3 * n_, names_),
        J_("J", 9, names_),
        adj_("adj", 9, names_),
        h_("h", 3 * n_, names_),
        T_("T", 6, names_),
        a_("a", 3, names_),
        t_("t_Pa", 3, names_) {
    for (int k = 0; k < dim_; ++k) names_[xi(k)] = "xi[" + str(k) + "]";
    for (const symbol* s : {&lambda_, &mu_, &rho_, &rcp_, &rcs_, &cl_, &cm_, &lm_}) names_[*s] = s->get_name();
    for (int a = 0; a < n_; ++a)
      for (int k = 0; k < dim_; ++k) dN_.push_back(e.N[a].diff(xi(k)));
    auto max_degree = [&](const std::vector<ex>& v) {
      std::pair<int, int> d{0, 0};
      for (const auto& f : v) {
        const auto g = degree_of(e.family, f);
        d = {std::max(d.first, g.first), std::max(d.second, g.second)};
      }
      return std::pair<int, int>{2 * d.first, 2 * d.second};  // degree of a product of two of them
    };
    mass_degree_ = max_degree(e.N);
    mass_rule_ = rule_for(e.family, mass_degree_);
    if (dim_ == 3) {
      stiff_degree_ = max_degree(dN_);
      stiff_rule_ = rule_for(e.family, stiff_degree_);
    }
  }

  const Rule& mass_rule() const { return mass_rule_; }
  const Rule& stiffness_rule() const { return stiff_rule_; }
  std::pair<int, int> mass_degree() const { return mass_degree_; }
  std::pair<int, int> stiffness_degree() const { return stiff_degree_; }

  KernelCode run(const std::string& banner) {
    KernelCode k;
    std::ostringstream fn;
    auto count = [&k](const std::string& f, long ops) {
      k.operations_by_function[f] += ops;
      k.operations += ops;
    };
    count("shape_values", shape_values(fn));
    count("shape_gradients", shape_gradients(fn));
    count("contains", contains(fn));
    if (dim_ == 3 && tabulated()) {
      tabulated_helpers(fn);
      count("stiffness", t_stiffness(fn));
      count("mass", t_mass(fn));
      if (e_.lumped) throw std::runtime_error("fem codegen: " + e_.name + ": row-sum lumping of a tabulated element");
      if (!e_.nodal_weights.empty()) count("mass_nodal", t_mass_nodal(fn));
      count("jacobian_determinants", t_jacobian_determinants(fn));
      count("volume", t_volume(fn));
    } else if (dim_ == 3) {
      count("stiffness", stiffness(fn));
      count("mass", mass(fn));
      if (e_.lumped) count("mass_lumped", mass_lumped(fn));
      // The nodal mass is emitted by the tabulated kernels only (the P2+ elements are large).
      if (!e_.nodal_weights.empty())
        throw std::runtime_error("fem codegen: " + e_.name + ": a nodal mass needs the tabulated kernels");
      count("jacobian_determinants", jacobian_determinants(fn));
      count("volume", volume(fn));
    } else {
      count("area", area(fn));
      count("traction_load", traction(fn));
      count("dashpot", dashpot(fn, false));
      if (e_.lumped) count("dashpot_lumped", dashpot(fn, true));
    }
    k.stiffness_points = static_cast<int>(stiff_rule_.points.size());
    k.mass_points = static_cast<int>(mass_rule_.points.size());

    std::ostringstream c;
    std::string ops_line = "Arithmetic after common-subexpression elimination:";
    for (const auto& [f, o] : k.operations_by_function) ops_line += " " + f + " " + std::to_string(o);
    c << banner << "// Element " << e_.name << ": " << e_.description << "\n// " << ops_line << ".\n"
      << "#include <cmath>\n\n#include \"roadvib/element_kernels/element_kernels.hpp\"\n\n"
      << "namespace roadvib::fem::generated {\nnamespace {\n\n" << printer_helpers() << "\n";
    std::vector<double> nodes;
    for (const auto& p : e_.nodes)
      for (const auto& x : p) nodes.push_back(to_double(x));
    c << table("kNodes", nodes);
    std::vector<double> centre;
    const ex measure = integrate_exact(e_.family, 1);
    for (int j = 0; j < dim_; ++j) centre.push_back(to_double(integrate_exact(e_.family, xi(j)) / measure));
    c << table("kCentre", centre);
    auto rule_tables = [&](const Rule& r, const std::string& tag) {
      std::vector<double> x, w;
      for (std::size_t q = 0; q < r.points.size(); ++q) {
        for (const auto& v : r.points[q]) x.push_back(to_double(v));
        w.push_back(to_double(r.weights[q]));
      }
      if (!x.empty()) c << table("k" + tag + "Xi", x) << table("k" + tag + "W", w);
    };
    rule_tables(stiff_rule_, "Stiffness");
    rule_tables(mass_rule_, "Mass");
    if (!e_.nodal_weights.empty()) {
      std::vector<double> w;
      for (const auto& x : e_.nodal_weights) w.push_back(to_double(x));
      c << table("kNodalW", w);
    }
    if (dim_ == 3 && tabulated()) {
      // The shape functions and their gradients at the rules' points and at the nodes, [point][node]([k]).
      auto values = [&](const std::vector<std::vector<ex>>& pts, bool gradients) {
        std::vector<double> v;
        for (const auto& pt : pts)
          for (int a = 0; a < n_; ++a)
            if (gradients)
              for (int kk = 0; kk < 3; ++kk) v.push_back(to_double(dN_at(a, kk, pt)));
            else
              v.push_back(to_double(at(e_.N[a], pt)));
        return v;
      };
      c << table("kStiffnessDN", values(stiff_rule_.points, true)) << table("kMassN", values(mass_rule_.points, false))
        << table("kMassDN", values(mass_rule_.points, true)) << table("kNodesDN", values(e_.nodes, true));
    }
    c << "\n" << fn.str() << "}  // namespace\n\n";
    auto rule_ref = [](const Rule& r, const std::string& tag) {
      if (r.points.empty()) return std::string("{0, 0, nullptr, nullptr}");
      return "{" + str(static_cast<int>(r.points.size())) + ", " + str(r.degree) + ", k" + tag + "Xi, k" + tag + "W}";
    };
    const bool vol = dim_ == 3;
    auto f = [](bool has, const char* name) { return std::string(has ? name : "nullptr"); };
    c << "constinit const ElementKernel kernel_" << e_.name << "{\n    Shape::" << e_.name << ", \"" << e_.name
      << "\", " << dim_ << ", " << n_ << ", " << e_.order << ", kNodes, kCentre,\n    "
      << rule_ref(stiff_rule_, "Stiffness") << ", " << rule_ref(mass_rule_, "Mass")
      << ",\n    shape_values, shape_gradients, contains,\n    " << f(vol, "stiffness") << ", " << f(vol, "mass") << ", "
      << f(vol && e_.lumped, "mass_lumped") << ", " << f(vol && !e_.nodal_weights.empty(), "mass_nodal") << ", "
      << f(!e_.nodal_weights.empty(), "kNodalW") << ", " << f(vol, "jacobian_determinants") << ", " << f(vol, "volume") << ",\n    " << f(!vol, "traction_load") << ", " << f(!vol, "dashpot") << ", "
      << f(!vol && e_.lumped, "dashpot_lumped") << ", " << f(!vol, "area") << "};\n\n"
      << "}  // namespace roadvib::fem::generated\n";
    k.source = c.str();
    return k;
  }

 private:
  std::string w_literal(const Rule& r, std::size_t q) const { return shortest_double(to_double(r.weights[q])); }
  std::string pt_comment(const Rule& r, std::size_t q) const {
    std::string s = "quadrature point " + std::to_string(q) + ": xi = (";
    for (std::size_t k = 0; k < r.points[q].size(); ++k)
      s += (k ? ", " : "") + shortest_double(to_double(r.points[q][k]));
    return s + "), w = " + w_literal(r, q);
  }
  ex dN_at(int a, int k, const std::vector<ex>& pt) const { return at(dN_[static_cast<std::size_t>(a * dim_ + k)], pt); }

  long shape_values(std::ostream& s) {
    s << "void shape_values(const double* xi, double* N) {\n";
    std::vector<Out> o;
    for (int a = 0; a < n_; ++a) o.push_back({"N[" + str(a) + "]", "=", e_.N[a]});
    const long ops = block(s, "  ", names_, o);
    s << "}\n\n";
    return ops;
  }
  long shape_gradients(std::ostream& s) {
    s << "void shape_gradients(const double* xi, double* dN) {\n";
    std::vector<Out> o;
    for (int i = 0; i < n_ * dim_; ++i) o.push_back({"dN[" + str(i) + "]", "=", dN_[i]});
    std::set<std::string> used;
    long ops = block(s, "  ", names_, o, &used);
    bool any = false;
    for (int k = 0; k < dim_; ++k) any = any || used.count("xi[" + str(k) + "]");
    if (!any) s << "  (void)xi;  // constant gradients\n";
    s << "}\n\n";
    return ops;
  }
  // The reference element as inequalities (element_kernel.hpp): simplices xi_k >= 0 and sum xi_k <= 1, the
  // wedge the triangle's and |zeta| <= 1, quadrilaterals and hexahedra |xi_k| <= 1; each relaxed by tol.
  long contains(std::ostream& s) {
    auto x = [](int k) { return "xi[" + str(k) + "]"; };
    std::vector<std::string> c;
    long ops = 0;
    const bool simplex_base = e_.family == Family::triangle || e_.family == Family::tetrahedron || e_.family == Family::wedge;
    const int simplex_dim = e_.family == Family::wedge ? 2 : dim_;
    if (simplex_base) {
      std::string sum;
      for (int k = 0; k < simplex_dim; ++k) {
        c.push_back(x(k) + " >= -tol");
        sum += (k ? " + " : "") + x(k);
      }
      c.push_back(sum + " <= 1.0 + tol");
      ops += 2 * simplex_dim + 1;
    }
    for (int k = simplex_base ? simplex_dim : 0; k < dim_; ++k) {
      c.push_back("std::abs(" + x(k) + ") <= 1.0 + tol");
      ops += 2;
    }
    s << "bool contains(const double* xi, double tol) {\n  return ";
    for (std::size_t i = 0; i < c.size(); ++i) s << (i ? " &&\n         " : "") << c[i];
    s << ";\n}\n\n";
    return ops + static_cast<long>(c.size()) - 1;
  }
  // d x_i / d xi_k at a reference point: sum_a dN_a/dxi_k X_ai.
  ex dX(int i, int k, const std::vector<ex>& pt) {
    ex v = 0;
    for (int a = 0; a < n_; ++a) v += dN_at(a, k, pt) * X_[3 * a + i];
    return v;
  }
  // double J[9] at a point of rule r.
  long jacobian(std::ostream& s, const std::string& ind, const std::vector<ex>& pt) {
    s << ind << "double J[9];\n";
    std::vector<Out> o;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) o.push_back({"J[" + str(3 * i + k) + "]", "=", dX(i, k, pt)});
    return block(s, ind, names_, o);
  }
  // Unrolled B^T D B accumulation only while upper-triangle entries x stiffness points <= the limit.
  bool loop_accumulation() const {
    const long m = 3L * n_;
    return m * (m + 1) / 2 * static_cast<long>(stiff_rule_.points.size()) > unroll_limit_;
  }
  ex Jm(int i, int k) const { return J_[3 * i + k]; }
  // adj(k, i) = cofactor(i, k), by the cyclic rule; det = sum_k J(0, k) adj(k, 0).
  long adjugate(std::ostream& s, const std::string& ind) {
    s << ind << "double adj[9];\n";
    std::vector<Out> o;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        o.push_back({"adj[" + str(3 * k + i) + "]", "=", Jm(i1, k1) * Jm(i2, k2) - Jm(i1, k2) * Jm(i2, k1)});
      }
    long ops = block(s, ind, names_, o);
    s << ind << "const double det = J[0] * adj[0] + J[1] * adj[3] + J[2] * adj[6];\n";
    return ops + 5;
  }
  ex det_of_J() const {
    ex d = 0;
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      d += Jm(0, k) * (Jm(1, k1) * Jm(2, k2) - Jm(1, k2) * Jm(2, k1));
    }
    return d;
  }

  long stiffness(std::ostream& s) {
    const int m = 3 * n_;
    s << "void stiffness(const double* X, double lambda_Pa, double mu_Pa, double* Ke) {\n";
    if (loop_accumulation()) s << "  for (int r = 0; r < " << m * m << "; ++r) Ke[r] = 0.0;\n";
    long ops = 0;
    for (std::size_t q = 0; q < stiff_rule_.points.size(); ++q) {
      const auto& pt = stiff_rule_.points[q];
      s << "  {  // " << pt_comment(stiff_rule_, q) << "\n";
      ops += jacobian(s, "    ", pt);
      ops += adjugate(s, "    ");
      s << "    double h[" << m << "];\n";
      std::vector<Out> o;
      for (int a = 0; a < n_; ++a)
        for (int i = 0; i < 3; ++i) {
          ex v = 0;
          for (int k = 0; k < 3; ++k) v += dN_at(a, k, pt) * adj_[3 * k + i];
          o.push_back({"h[" + str(3 * a + i) + "]", "=", v});
        }
      ops += block(s, "    ", names_, o);
      s << "    const double c = " << w_literal(stiff_rule_, q) << " / std::abs(det);\n"
        << "    const double cl = c * lambda_Pa, cm = c * mu_Pa" << (loop_accumulation() ? ";\n" : ", lm = cl + cm;\n");
      ops += 4;
      if (loop_accumulation()) {
        // Too many entries to unroll at every point (compile time): the node-pair loop over h.
        s << "    for (int a = 0; a < " << n_ << "; ++a)\n      for (int b = a; b < " << n_ << "; ++b) {\n"
          << "        const double* ha = h + 3 * a;\n        const double* hb = h + 3 * b;\n"
          << "        const double dot = cm * (ha[0] * hb[0] + ha[1] * hb[1] + ha[2] * hb[2]);\n"
          << "        for (int i = 0; i < 3; ++i)\n          for (int j = 0; j < 3; ++j)\n"
          << "            Ke[(3 * a + i) * " << m << " + 3 * b + j] += cl * ha[i] * hb[j] + cm * ha[j] * hb[i] + (i == j ? dot : 0.0);\n"
          << "      }\n  }\n";
        ops += static_cast<long>(n_ * (n_ + 1) / 2) * (6 + 9 * 6);
        continue;
      }
      o.clear();
      const std::string op = q == 0 ? "=" : "+=";
      for (int a = 0; a < n_; ++a)
        for (int i = 0; i < 3; ++i)
          for (int b = 0; b < n_; ++b)
            for (int j = 0; j < 3; ++j) {
              const int I = 3 * a + i, Jx = 3 * b + j;
              if (Jx < I) continue;
              ex v;
              if (i == j) {
                ex dot = 0;
                for (int l = 0; l < 3; ++l) dot += h_[3 * a + l] * h_[3 * b + l];
                v = lm_ * h_[I] * h_[3 * b + i] + cm_ * dot;
              } else if (a == b) {
                v = lm_ * h_[I] * h_[Jx];
              } else {
                v = cl_ * h_[I] * h_[Jx] + cm_ * h_[3 * a + j] * h_[3 * b + i];
              }
              o.push_back({"Ke[" + str(I * m + Jx) + "]", op, v});
            }
      ops += block(s, "    ", names_, o);
      s << "  }\n";
    }
    s << "  for (int r = 1; r < " << m << "; ++r)\n    for (int c = 0; c < r; ++c) Ke[r * " << m << " + c] = Ke[c * "
      << m << " + r];\n}\n\n";
    return ops;
  }

  // Tabulated kernels: elements whose unrolled code would be too large to compile in reasonable time
  // (nodes x points of both rules above kTabulateLimit) loop over tables of dN and N at the rules' points
  // instead: the same formulas as the unrolled kernels, J = sum_a dN_a X_a, adj J by cyclic cofactors,
  // h = adj^T dN (det J dN/dx) and the node-pair B^T D B accumulation.
  static constexpr long kTabulateLimit = 2000;
  bool tabulated() const {
    return static_cast<long>(n_) * static_cast<long>(stiff_rule_.points.size() + mass_rule_.points.size()) > kTabulateLimit;
  }
  void tabulated_helpers(std::ostream& s) const {
    s << "// J[3i + k] = sum_a dN[3a + k] X[3a + i]; returns det J, adj = det J J^-1 (cyclic cofactors).\n"
      << "double jacobian_adjugate(const double* dN, const double* X, double* adj) {\n"
      << "  double J[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};\n"
      << "  for (int a = 0; a < " << n_ << "; ++a)\n    for (int i = 0; i < 3; ++i)\n      for (int k = 0; k < 3; ++k) J[3 * i + k] += dN[3 * a + k] * X[3 * a + i];\n"
      << "  for (int k = 0; k < 3; ++k)\n    for (int i = 0; i < 3; ++i) {\n"
      << "      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, k1 = (k + 1) % 3, k2 = (k + 2) % 3;\n"
      << "      adj[3 * k + i] = J[3 * i1 + k1] * J[3 * i2 + k2] - J[3 * i1 + k2] * J[3 * i2 + k1];\n    }\n"
      << "  return J[0] * adj[0] + J[1] * adj[3] + J[2] * adj[6];\n}\n\n";
  }
  long t_stiffness(std::ostream& s) const {
    const int m = 3 * n_;
    const auto nq = stiff_rule_.points.size();
    s << "void stiffness(const double* X, double lambda_Pa, double mu_Pa, double* Ke) {\n"
      << "  for (int r = 0; r < " << m * m << "; ++r) Ke[r] = 0.0;\n"
      << "  for (int q = 0; q < " << nq << "; ++q) {\n"
      << "    const double* dN = kStiffnessDN + q * " << 3 * n_ << ";\n    double adj[9];\n"
      << "    const double det = jacobian_adjugate(dN, X, adj);\n    double h[" << m << "];\n"
      << "    for (int a = 0; a < " << n_ << "; ++a)\n      for (int i = 0; i < 3; ++i)\n"
      << "        h[3 * a + i] = dN[3 * a] * adj[i] + dN[3 * a + 1] * adj[3 + i] + dN[3 * a + 2] * adj[6 + i];\n"
      << "    const double c = kStiffnessW[q] / std::abs(det), cl = c * lambda_Pa, cm = c * mu_Pa;\n"
      << "    for (int a = 0; a < " << n_ << "; ++a)\n      for (int b = a; b < " << n_ << "; ++b) {\n"
      << "        const double* ha = h + 3 * a;\n        const double* hb = h + 3 * b;\n"
      << "        const double dot = cm * (ha[0] * hb[0] + ha[1] * hb[1] + ha[2] * hb[2]);\n"
      << "        for (int i = 0; i < 3; ++i)\n          for (int j = 0; j < 3; ++j)\n"
      << "            Ke[(3 * a + i) * " << m << " + 3 * b + j] += cl * ha[i] * hb[j] + cm * ha[j] * hb[i] + (i == j ? dot : 0.0);\n"
      << "      }\n  }\n"
      << "  for (int r = 1; r < " << m << "; ++r)\n    for (int c = 0; c < r; ++c) Ke[r * " << m << " + c] = Ke[c * " << m << " + r];\n}\n\n";
    return static_cast<long>(nq) * (n_ * 27 + 30 + n_ * 15 + static_cast<long>(n_ * (n_ + 1) / 2) * 60);
  }
  long t_mass(std::ostream& s) const {
    const int m = 3 * n_;
    const auto nq = mass_rule_.points.size();
    s << "void mass(const double* X, double rho_kg_m3, double* Me) {\n"
      << "  double mab[" << n_ * n_ << "] = {};\n"
      << "  for (int q = 0; q < " << nq << "; ++q) {\n    double adj[9];\n"
      << "    const double sq = rho_kg_m3 * kMassW[q] * std::abs(jacobian_adjugate(kMassDN + q * " << 3 * n_ << ", X, adj));\n"
      << "    const double* N = kMassN + q * " << n_ << ";\n"
      << "    for (int a = 0; a < " << n_ << "; ++a)\n      for (int b = 0; b < " << n_ << "; ++b) mab[a * " << n_ << " + b] += sq * N[a] * N[b];\n  }\n"
      << "  for (int r = 0; r < " << m * m << "; ++r) Me[r] = 0.0;\n"
      << "  for (int a = 0; a < " << n_ << "; ++a)\n    for (int b = 0; b < " << n_ << "; ++b)\n"
      << "      for (int i = 0; i < 3; ++i) Me[(3 * a + i) * " << m << " + 3 * b + i] = mab[a * " << n_ << " + b];\n}\n\n";
    return static_cast<long>(nq) * (n_ * 27 + 30 + 2 * n_ * n_);
  }
  long t_mass_nodal(std::ostream& s) const {
    s << "void mass_nodal(const double* X, double rho_kg_m3, double* ml) {\n"
      << "  for (int a = 0; a < " << n_ << "; ++a) {\n    double adj[9];\n"
      << "    ml[a] = rho_kg_m3 * kNodalW[a] * std::abs(jacobian_adjugate(kNodesDN + a * " << 3 * n_ << ", X, adj));\n  }\n}\n\n";
    return static_cast<long>(n_) * (n_ * 27 + 33);
  }
  long t_jacobian_determinants(std::ostream& s) const {
    s << "void jacobian_determinants(const double* X, double* det) {\n"
      << "  for (int q = 0; q < " << mass_rule_.points.size() << "; ++q) {\n    double adj[9];\n"
      << "    det[q] = jacobian_adjugate(kMassDN + q * " << 3 * n_ << ", X, adj);\n  }\n}\n\n";
    return static_cast<long>(mass_rule_.points.size()) * (n_ * 27 + 30);
  }
  long t_volume(std::ostream& s) const {
    s << "double volume(const double* X) {\n  double v = 0.0;\n"
      << "  for (int q = 0; q < " << mass_rule_.points.size() << "; ++q) {\n    double adj[9];\n"
      << "    v += kMassW[q] * jacobian_adjugate(kMassDN + q * " << 3 * n_ << ", X, adj);\n  }\n  return v;\n}\n\n";
    return static_cast<long>(mass_rule_.points.size()) * (n_ * 27 + 32);
  }

  // double s[nq]: w_q |det J_q| (or signed) at the mass rule's points.
  long measures(std::ostream& s, bool absolute) {
    const std::size_t nq = mass_rule_.points.size();
    long ops = 0;
    s << "  double s[" << nq << "];\n";
    for (std::size_t q = 0; q < nq; ++q) {
      s << "  {  // " << pt_comment(mass_rule_, q) << "\n";
      ops += point_det(s, q, "det", true);
      s << "    s[" << q << "] = " << w_literal(mass_rule_, q) << (absolute ? " * std::abs(det);\n" : " * det;\n");
      ops += 1;
      s << "  }\n";
    }
    return ops;
  }
  // J and then lhs = det J at mass-rule point q (inside the caller's scope; declare: lhs is a new double).
  long point_det(std::ostream& s, std::size_t q, const std::string& lhs, bool declare) {
    long ops = jacobian(s, "    ", mass_rule_.points[q]);
    if (declare) s << "    double " << lhs << ";\n";
    return ops + block(s, "    ", names_, {{lhs, "=", det_of_J()}});
  }
  long jacobian_determinants(std::ostream& s) {
    s << "void jacobian_determinants(const double* X, double* det) {\n";
    long ops = 0;
    for (std::size_t q = 0; q < mass_rule_.points.size(); ++q) {
      s << "  {  // " << pt_comment(mass_rule_, q) << "\n";
      ops += point_det(s, q, "det[" + std::to_string(q) + "]", false);
      s << "  }\n";
    }
    s << "}\n\n";
    return ops;
  }
  ex s_sym(std::size_t q) {
    while (s_.size() <= q) {
      s_.emplace_back("s[" + std::to_string(s_.size()) + "]");
      names_[s_.back()] = s_.back().get_name();
    }
    return s_[q];
  }
  // sum_q f(q) s[q] with constant f.
  ex weighted(const std::function<ex(std::size_t)>& f) {
    ex v = 0;
    for (std::size_t q = 0; q < mass_rule_.points.size(); ++q) v += f(q) * s_sym(q);
    return v;
  }
  ex N_at(int a, std::size_t q) const { return at(e_.N[a], mass_rule_.points[q]); }

  long mass(std::ostream& s) {
    const int m = 3 * n_;
    s << "void mass(const double* X, double rho_kg_m3, double* Me) {\n";
    long ops = measures(s, true);
    s << "  double mab[" << n_ * n_ << "];\n";
    std::vector<Out> o;
    for (int a = 0; a < n_; ++a)
      for (int b = a; b < n_; ++b)
        o.push_back({"mab[" + str(a * n_ + b) + "]", "=", rho_ * weighted([&](std::size_t q) { return N_at(a, q) * N_at(b, q); })});
    ops += block(s, "  ", names_, o);
    s << "  for (int r = 0; r < " << m * m << "; ++r) Me[r] = 0.0;\n"
      << "  for (int a = 0; a < " << n_ << "; ++a)\n    for (int b = 0; b < " << n_ << "; ++b) {\n"
      << "      const double v = a <= b ? mab[a * " << n_ << " + b] : mab[b * " << n_ << " + a];\n"
      << "      for (int i = 0; i < 3; ++i) Me[(3 * a + i) * " << m << " + 3 * b + i] = v;\n    }\n}\n\n";
    return ops;
  }
  long mass_lumped(std::ostream& s) {
    s << "void mass_lumped(const double* X, double rho_kg_m3, double* ml) {\n";
    long ops = measures(s, true);
    std::vector<Out> o;
    for (int a = 0; a < n_; ++a)
      o.push_back({"ml[" + str(a) + "]", "=", rho_ * weighted([&](std::size_t q) { return N_at(a, q); })});
    ops += block(s, "  ", names_, o);
    s << "}\n\n";
    return ops;
  }
  long volume(std::ostream& s) {
    s << "double volume(const double* X) {\n";
    long ops = measures(s, false);
    s << "  double v = 0.0;\n  for (double x : s) v += x;\n  return v;\n}\n\n";
    return ops + static_cast<long>(mass_rule_.points.size());
  }

  // Face: double a[3] (area vector) and sa = |a| at mass-rule point q.
  long area_vector(std::ostream& s, std::size_t q) {
    const auto& pt = mass_rule_.points[q];
    s << "    double T[6];\n";
    std::vector<Out> o;
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 3; ++i) o.push_back({"T[" + str(3 * k + i) + "]", "=", dX(i, k, pt)});
    long ops = block(s, "    ", names_, o);
    s << "    double a[3];\n";
    o.clear();
    for (int i = 0; i < 3; ++i) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      o.push_back({"a[" + str(i) + "]", "=", T_[i1] * T_[3 + i2] - T_[i2] * T_[3 + i1]});
    }
    ops += block(s, "    ", names_, o);
    s << "    const double sa = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);\n";
    return ops + 6;
  }
  long face_measures(std::ostream& s) {
    const std::size_t nq = mass_rule_.points.size();
    long ops = 0;
    s << "  double s[" << nq << "];\n";
    for (std::size_t q = 0; q < nq; ++q) {
      s << "  {  // " << pt_comment(mass_rule_, q) << "\n";
      ops += area_vector(s, q);
      s << "    s[" << q << "] = " << w_literal(mass_rule_, q) << " * sa;\n  }\n";
      ops += 1;
    }
    return ops;
  }
  long area(std::ostream& s) {
    s << "double area(const double* X) {\n";
    long ops = face_measures(s);
    s << "  double v = 0.0;\n  for (double x : s) v += x;\n  return v;\n}\n\n";
    return ops + static_cast<long>(mass_rule_.points.size());
  }
  long traction(std::ostream& s) {
    s << "void traction_load(const double* X, const double* t_Pa, double* f) {\n";
    long ops = face_measures(s);
    std::vector<Out> o;
    for (int a = 0; a < n_; ++a) {
      const ex ia = weighted([&](std::size_t q) { return N_at(a, q); });
      for (int i = 0; i < 3; ++i) o.push_back({"f[" + str(3 * a + i) + "]", "=", t_[i] * ia});
    }
    ops += block(s, "  ", names_, o);
    s << "}\n\n";
    return ops;
  }
  ex D_sym(std::size_t q, int i, int j) {
    if (j < i) std::swap(i, j);
    const std::string nm = "D[" + std::to_string(9 * q + 3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(j)) + "]";
    for (const auto& d : D_)
      if (d.get_name() == nm) return d;
    D_.emplace_back(nm);
    names_[D_.back()] = nm;
    return D_.back();
  }
  // D_q = w [rho_cs |a| I + (rho_cp - rho_cs) a a^T / |a|] per point (upper triangle), then the matrix.
  long dashpot(std::ostream& s, bool lumped) {
    const std::size_t nq = mass_rule_.points.size();
    const int m = 3 * n_;
    s << "void " << (lumped ? "dashpot_lumped" : "dashpot") << "(const double* X, double rho_cp, double rho_cs, double* "
      << (lumped ? "Cl" : "Ce") << ") {\n  double D[" << 9 * nq << "];\n";
    long ops = 0;
    for (std::size_t q = 0; q < nq; ++q) {
      s << "  {  // " << pt_comment(mass_rule_, q) << "\n";
      ops += area_vector(s, q);
      s << "    const double cn = " << w_literal(mass_rule_, q) << " * (rho_cp - rho_cs) / sa, ct = "
        << w_literal(mass_rule_, q) << " * rho_cs * sa;\n";
      ops += 5;
      for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) {
          s << "    D[" << 9 * q + 3 * i + j << "] = cn * a[" << i << "] * a[" << j << "]" << (i == j ? " + ct" : "") << ";\n";
          ops += i == j ? 3 : 2;
        }
      s << "  }\n";
    }
    std::vector<Out> o;
    if (lumped) {
      for (int a = 0; a < n_; ++a)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            ex v = 0;
            for (std::size_t q = 0; q < nq; ++q) v += N_at(a, q) * D_sym(q, i, j);
            o.push_back({"Cl[" + str(9 * a + 3 * i + j) + "]", "=", v});
          }
      ops += block(s, "  ", names_, o);
      s << "}\n\n";
      return ops;
    }
    for (int a = 0; a < n_; ++a)
      for (int i = 0; i < 3; ++i)
        for (int b = 0; b < n_; ++b)
          for (int j = 0; j < 3; ++j) {
            const int I = 3 * a + i, Jx = 3 * b + j;
            if (Jx < I) continue;
            ex v = 0;
            for (std::size_t q = 0; q < nq; ++q) v += N_at(a, q) * N_at(b, q) * D_sym(q, i, j);
            o.push_back({"Ce[" + str(I * m + Jx) + "]", "=", v});
          }
    ops += block(s, "  ", names_, o);
    s << "  for (int r = 1; r < " << m << "; ++r)\n    for (int c = 0; c < r; ++c) Ce[r * " << m << " + c] = Ce[c * "
      << m << " + r];\n}\n\n";
    return ops;
  }

  const ElementDef& e_;
  long unroll_limit_;
  int n_, dim_;
  Names names_;
  SymArray X_, J_, adj_, h_, T_, a_, t_;
  symbol lambda_{"lambda_Pa"}, mu_{"mu_Pa"}, rho_{"rho_kg_m3"}, rcp_{"rho_cp"}, rcs_{"rho_cs"}, cl_{"cl"}, cm_{"cm"},
      lm_{"lm"};
  std::vector<symbol> s_, D_;
  std::vector<ex> dN_;
  Rule mass_rule_, stiff_rule_;
  std::pair<int, int> mass_degree_{0, 0}, stiff_degree_{0, 0};
};

}  // namespace

std::vector<std::string> check_definition(const ElementDef& e) {
  std::vector<std::string> err;
  const int dim = family_dim(e.family);
  const std::string who = "element " + e.name + ": ";
  if (e.N.size() != e.nodes.size()) return {who + "the numbers of shape functions and nodes differ"};
  for (const auto& p : e.nodes)
    if (static_cast<int>(p.size()) != dim) return {who + "a node has the wrong number of coordinates"};
  ex sum = 0;
  for (std::size_t a = 0; a < e.N.size(); ++a) {
    sum += e.N[a];
    for (std::size_t b = 0; b < e.nodes.size(); ++b) {
      GiNaC::exmap m;
      for (int k = 0; k < dim; ++k) m[xi(k)] = e.nodes[b][static_cast<std::size_t>(k)];
      const ex v = e.N[a].subs(m).expand();
      if (!(v - (a == b ? 1 : 0)).is_zero())
        err.push_back(who + "N" + std::to_string(a) + " at node " + std::to_string(b) + " is not " + (a == b ? "1" : "0"));
    }
  }
  if (!(sum.expand() - 1).is_zero()) err.push_back(who + "the shape functions do not sum to 1");
  if (!err.empty()) return err;
  // The rules chosen for the element must be exact for every monomial of the degree of N_a N_b (mass)
  // and dN_a/dxi_k dN_b/dxi_l (stiffness) on the reference element (the affine case): checked in
  // double against the exact monomial integrals (quadrature.hpp).
  Emitter em(e);
  auto check = [&](const Rule& r, std::pair<int, int> deg, const std::string& what) {
    const int d = std::max(deg.first, deg.second);
    for (int a = 0; a <= d; ++a)
      for (int b = 0; b <= d; ++b)
        for (int c = 0; c <= (dim == 3 ? d : 0); ++c) {
          bool within = false;
          switch (e.family) {
            case Family::triangle:
            case Family::tetrahedron: within = a + b + c <= deg.first; break;
            case Family::quadrilateral:
            case Family::hexahedron: within = std::max({a, b, c}) <= deg.first; break;
            case Family::wedge: within = a + b <= deg.first && c <= deg.second; break;
          }
          if (!within) continue;
          double v = 0;
          for (std::size_t q = 0; q < r.points.size(); ++q) {
            const auto& p = r.points[q];
            v += to_double(r.weights[q]) * std::pow(to_double(p[0]), a) * std::pow(to_double(p[1]), b) *
                 (dim == 3 ? std::pow(to_double(p[2]), c) : 1.0);
          }
          ex mono = GiNaC::pow(xi(0), a) * GiNaC::pow(xi(1), b);
          if (dim == 3) mono *= GiNaC::pow(xi(2), c);
          const double exact = to_double(integrate_exact(e.family, mono));
          if (std::abs(v - exact) > 1e-14 * std::max(1.0, std::abs(exact)))
            err.push_back(who + "the " + what + " rule is not exact for xi^" + std::to_string(a) + " eta^" +
                          std::to_string(b) + " zeta^" + std::to_string(c));
        }
  };
  check(em.mass_rule(), em.mass_degree(), "mass");
  if (dim == 3) check(em.stiffness_rule(), em.stiffness_degree(), "stiffness");
  if (!e.nodal_weights.empty()) {
    // The nodal rule (Geevers, Mulder & van der Vegt 2018, conditions of section 3): positive weights,
    // exact for every shape function and for every polynomial of total degree 2 order - 1 (simplices; on
    // wedges that degree in (xi, eta) and in zeta).
    if (e.nodal_weights.size() != e.nodes.size()) return {who + "one nodal weight per node"};
    if (e.family != Family::triangle && e.family != Family::tetrahedron && e.family != Family::wedge)
      return {who + "nodal weights are checked on simplices and wedges only"};
    Rule nodal;
    nodal.points = e.nodes, nodal.weights = e.nodal_weights;
    for (std::size_t a = 0; a < e.nodes.size(); ++a) {
      if (!(e.nodal_weights[a].evalf() > 0)) err.push_back(who + "nodal weight " + std::to_string(a) + " is not positive");
      if (!(e.nodal_weights[a] - integrate_exact(e.family, e.N[a])).expand().is_zero())
        err.push_back(who + "nodal weight " + std::to_string(a) + " is not the integral of N" + std::to_string(a));
    }
    check(nodal, {2 * e.order - 1, e.family == Family::wedge ? 2 * e.order - 1 : 0}, "nodal");
  }
  return err;
}

KernelCode emit_kernel(const ElementDef& e, const std::string& banner, long unroll_limit) {
  return Emitter(e, unroll_limit).run(banner);
}

std::string emit_header(const std::vector<ElementDef>& all, const std::string& banner) {
  std::ostringstream h;
  h << banner << "#pragma once\n\n#include \"roadvib/fem/element_kernel.hpp\"\n\nnamespace roadvib::fem::generated {\n\n";
  for (const auto& e : all) h << "extern const ElementKernel kernel_" << e.name << ";  // " << e.description << "\n";
  h << "\n}  // namespace roadvib::fem::generated\n";
  return h.str();
}

std::string emit_registry(const std::vector<ElementDef>& all, const std::string& banner) {
  std::ostringstream c;
  c << banner << "#include <stdexcept>\n\n#include \"roadvib/element_kernels/element_kernels.hpp\"\n\nnamespace roadvib::fem {\n\n"
    << "const ElementKernel& element_kernel(Shape s) {\n  switch (s) {\n";
  for (const auto& e : all) c << "    case Shape::" << e.name << ": return generated::kernel_" << e.name << ";\n";
  c << "    default: break;\n  }\n  throw std::out_of_range(\"element_kernel: no generated kernel for this shape\");\n}\n\n"
    << "}  // namespace roadvib::fem\n";
  return c.str();
}

}  // namespace roadvib::codegen::elements
