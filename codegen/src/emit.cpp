// C++ emitter of generated models (emit.hpp). Every function body is one CSE block: declarations of
// the parameters and coordinates it uses, its temporaries, then its outputs.
#include "roadvib/codegen/emit.hpp"

#include <cstdio>
#include <set>
#include <sstream>

#include "roadvib/codegen/printer.hpp"

namespace roadvib::codegen {
namespace {

using GiNaC::ex;
using Names = std::map<ex, std::string, GiNaC::ex_is_less>;

std::string literal(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    if (c == '\n') {
      r += "\\n";
      continue;
    }
    r += c;
  }
  return r + "\"";
}

std::string dbl(double v) { return shortest_double(v); }

// One output of a block: `lhs = expr;`, grouped under `guard` (a pointer that may be null) if given.
struct Output {
  std::string guard, lhs;
  ex value;
};

class Block {
 public:
  Block(const ModelData& m, const Derived& d) : m_(m) {
    for (const auto& p : m.params) names_[p.sym] = p.name;
    for (int j = 0; j < m.n_all(); ++j) {
      const auto& c = m.coord(j);
      names_[c.q] = "q_" + c.name;
      names_[c.qd] = "qd_" + c.name;
      names_[c.qdd] = "qdd_" + c.name;
    }
    names_[m.t] = "t";
    for (int i = 0; i < 3; ++i) names_[d.F[i]] = "F[" + std::to_string(i) + "]";
  }
  void add(std::string guard, std::string lhs, ex value) {
    outputs_.push_back({std::move(guard), std::move(lhs), std::move(value)});
  }
  // The body text (indented by `indent`), and the list of function arguments it leaves unused.
  std::string text(const std::string& indent, const std::vector<std::string>& args, long& ops) {
    // Three candidate forms of the outputs; the one with the fewest operations after CSE is printed.
    std::vector<ex> derived, expanded, mixed;
    for (const auto& o : outputs_) {
      derived.push_back(o.value);
      expanded.push_back(o.value.expand());
      mixed.push_back(cheaper(o.value));
    }
    std::vector<ex> all = derived;
    long best = block_cost(derived);
    for (const auto* v : {&mixed, &expanded}) {
      const long c = block_cost(*v);
      if (c < best) {
        best = c;
        all = *v;
      }
    }
    CsePrinter pr(names_);
    pr.analyze(all);
    std::vector<std::string> rhs;
    for (const auto& e : all) rhs.push_back(pr.print(e));
    ops = pr.operations();
    std::ostringstream s;
    // Declarations of what is used, in model order.
    std::set<std::string> arrays;
    for (std::size_t i = 0; i < m_.params.size(); ++i)
      if (pr.used().count(m_.params[i].name)) s << indent << "const double " << m_.params[i].name << " = p_[" << i << "];\n";
    for (const char* pre : {"q", "qd", "qdd"})
      for (int j = 0; j < m_.n_all(); ++j) {
        const std::string n = std::string(pre) + "_" + m_.coord(j).name;
        if (!pr.used().count(n)) continue;
        s << indent << "const double " << n << " = " << pre << "[" << j << "];\n";
        arrays.insert(pre);
      }
    if (pr.used().count("t")) arrays.insert("t");
    for (int i = 0; i < 3; ++i)
      if (pr.used().count("F[" + std::to_string(i) + "]")) arrays.insert("F");
    for (const auto& a : args)
      if (!arrays.count(a)) s << indent << "(void)" << a << ";\n";
    for (const auto& t : pr.temps()) s << indent << t << "\n";
    std::string open;
    for (std::size_t i = 0; i < outputs_.size(); ++i) {
      const auto& o = outputs_[i];
      if (o.guard != open) {
        if (!open.empty()) s << indent << "}\n";
        if (!o.guard.empty()) s << indent << "if (" << o.guard << ") {\n";
        open = o.guard;
      }
      s << indent << (open.empty() ? "" : "  ") << o.lhs << " = " << rhs[i] << ";\n";
    }
    if (!open.empty()) s << indent << "}\n";
    return s.str();
  }

 private:
  // The expanded form where it prints with fewer operations (it cancels terms such as
  // a (b + c) - a b that GiNaC keeps apart), else the form as derived.
  ex cheaper(const ex& e) const {
    const ex x = e.expand();
    if (x.is_equal(e)) return e;
    auto cost = [this](const ex& v) {
      CsePrinter p(names_);
      p.analyze({v});
      p.print(v);
      return p.operations();
    };
    return cost(x) < cost(e) ? x : e;
  }

  long block_cost(const std::vector<ex>& v) const {
    CsePrinter p(names_);
    p.analyze(v);
    for (const auto& e : v) p.print(e);
    return p.operations();
  }

  const ModelData& m_;
  Names names_;
  std::vector<Output> outputs_;
};

}  // namespace

GeneratedCode emit(const ModelData& m, const Derived& d) {
  GeneratedCode g;
  const std::string& N = m.name;
  const int nf = m.n_free(), na = m.n_all(), ni = m.n_imposed();
  auto count = [&g](const std::string& fn, long ops) {
    g.operations_by_function[fn] += ops;
    g.operations += ops;
  };
  std::ostringstream body;  // the function definitions of NAME.cpp
  long ops = 0;

  // imposed(t, qi, qdi, qddi)
  {
    Block b(m, d);
    for (int j = 0; j < ni; ++j) {
      b.add("", "qi[" + std::to_string(j) + "]", d.imposed_q[j]);
      b.add("", "qdi[" + std::to_string(j) + "]", d.imposed_qd[j]);
      b.add("", "qddi[" + std::to_string(j) + "]", d.imposed_qdd[j]);
    }
    body << "void " << N << "::imposed(double t, double* qi, double* qdi, double* qddi) const {\n"
         << b.text("  ", ni ? std::vector<std::string>{"t"} : std::vector<std::string>{"t", "qi", "qdi", "qddi"}, ops)
         << "}\n\n";
    count("imposed", ops);
  }
  // residual(t, q, qd, qdd, r)
  {
    Block b(m, d);
    for (int j = 0; j < na; ++j) b.add("", "r[" + std::to_string(j) + "]", d.residual[j]);
    body << "void " << N << "::residual(double t, const double* q, const double* qd, const double* qdd,\n"
         << "    double* r) const {\n"
         << b.text("  ", {"t", "q", "qd", "qdd"}, ops) << "}\n\n";
    count("residual", ops);
  }
  // jacobians(t, q, qd, qdd, dr_dq, dr_dqd, dr_dqdd)
  {
    Block b(m, d);
    const std::pair<const char*, const std::vector<ex>*> mats[] = {
        {"dr_dq", &d.dr_dq}, {"dr_dqd", &d.dr_dqd}, {"dr_dqdd", &d.dr_dqdd}};
    for (const auto& [nm, v] : mats)
      for (int k = 0; k < nf * nf; ++k) b.add(nm, std::string(nm) + "[" + std::to_string(k) + "]", (*v)[k]);
    body << "void " << N << "::jacobians(double t, const double* q, const double* qd, const double* qdd,\n"
         << "    double* dr_dq, double* dr_dqd, double* dr_dqdd) const {\n"
         << b.text("  ", {"t", "q", "qd", "qdd"}, ops) << "}\n\n";
    count("jacobians", ops);
  }
  // point(k, t, q, qd, out)
  {
    body << "void " << N << "::point(int k, double t, const double* q, const double* qd,\n"
         << "    roadvib::vehicle::PointKinematics& out) const {\n  switch (k) {\n";
    for (std::size_t k = 0; k < d.points.size(); ++k) {
      const auto& p = d.points[k];
      Block b(m, d);
      for (int i = 0; i < 3; ++i) b.add("", "out.pos[" + std::to_string(i) + "]", p.pos[i]);
      for (int i = 0; i < 3; ++i) b.add("", "out.vel[" + std::to_string(i) + "]", p.vel[i]);
      for (int i = 0; i < 3 * na; ++i) b.add("out.jac", "out.jac[" + std::to_string(i) + "]", p.jac[i]);
      for (int i = 0; i < 3 * nf; ++i) b.add("out.dvel_dq", "out.dvel_dq[" + std::to_string(i) + "]", p.dvel_dq[i]);
      body << "    case " << k << ": {  // " << m.points[k].name << "\n"
           << b.text("      ", {"t", "q", "qd"}, ops) << "      return;\n    }\n";
      count("point", ops);
    }
    body << "    default: break;\n  }\n  (void)t;\n  (void)q;\n  (void)qd;\n  (void)out;\n"
         << "  throw std::out_of_range(\"" << N << "::point: no point \" + std::to_string(k));\n}\n\n";
  }
  // point_force_stiffness(k, t, q, F, out)
  {
    body << "void " << N << "::point_force_stiffness(int k, double t, const double* q, const double F[3],\n"
         << "    double* out) const {\n  switch (k) {\n";
    for (std::size_t k = 0; k < d.points.size(); ++k) {
      Block b(m, d);
      for (int i = 0; i < na * nf; ++i) b.add("", "out[" + std::to_string(i) + "]", d.points[k].stiffness[i]);
      body << "    case " << k << ": {  // " << m.points[k].name << "\n"
           << b.text("      ", {"t", "q", "F"}, ops) << "      return;\n    }\n";
      count("point_force_stiffness", ops);
    }
    body << "    default: break;\n  }\n  (void)t;\n  (void)q;\n  (void)F;\n  (void)out;\n"
         << "  throw std::out_of_range(\"" << N << "::point_force_stiffness: no point \" + std::to_string(k));\n}\n\n";
  }

  // kinetic_energy(t, q, qd), potential_energy(t, q)
  {
    Block b(m, d);
    b.add("", "const double kinetic_J", d.kinetic);
    body << "double " << N << "::kinetic_energy(double t, const double* q, const double* qd) const {\n"
         << b.text("  ", {"t", "q", "qd"}, ops) << "  return kinetic_J;\n}\n\n";
    count("kinetic_energy", ops);
  }
  {
    Block b(m, d);
    b.add("", "const double potential_J", d.potential);
    body << "double " << N << "::potential_energy(double t, const double* q) const {\n"
         << b.text("  ", {"t", "q"}, ops) << "  return potential_J;\n}\n\n";
    count("potential_energy", ops);
  }

  // Banner.
  std::ostringstream ob;
  ob << "operations after common-subexpression elimination: " << g.operations << " (";
  bool first = true;
  for (const char* fn : {"imposed", "residual", "jacobians", "point", "point_force_stiffness", "kinetic_energy",
                         "potential_energy"}) {
    ob << (first ? "" : ", ") << fn << " " << g.operations_by_function[fn];
    first = false;
  }
  ob << ")";
  // The banner names the description by its file name only: the generated code does not depend on the
  // folder the description lives in (models/ or a ROADVIB_USER_MODELS folder).
  g.banner = "Generated by roadvib codegen " ROADVIB_VERSION " from the vehicle description " + N +
             ".cpp \u2014 do not edit.\n" +
             "Model " + N + ": " + m.description + "\n" + "Arithmetic " + ob.str() + ".";
  std::string banner_comment;
  {
    std::istringstream in(g.banner);
    for (std::string line; std::getline(in, line);) banner_comment += "// " + line + "\n";
  }

  // Header.
  std::ostringstream h;
  h << banner_comment << "#pragma once\n\n#include <memory>\n#include <span>\n#include <string_view>\n\n"
    << "#include \"roadvib/vehicle/multibody_model.hpp\"\n\nnamespace roadvib::models {\n\n"
    << "/// " << m.description << "\n"
    << "/// Coordinates: free first, then imposed; arrays column-major (see multibody_model.hpp).\n"
    << "class " << N << " final : public roadvib::vehicle::MultibodyModel {\n public:\n";
  h << "  // The model's name and one-line description (the registry's table reads them).\n"
    << "  static constexpr std::string_view kName = " << literal(N) << ";\n"
    << "  static constexpr std::string_view kDescription =\n      " << literal(m.description) << ";\n"
    << "  static constexpr int kNumParameters = " << m.params.size() << ";\n"
    << "  static constexpr int kNumFree = " << nf << ";\n"
    << "  static constexpr int kNumImposed = " << ni << ";\n"
    << "  static constexpr int kNumPoints = " << m.points.size() << ";\n"
    << "  static constexpr int kNumForceElements = " << m.forces.size() << ";\n";
  h << "  // Parameter indices (into parameters()).\n";
  for (std::size_t i = 0; i < m.params.size(); ++i)
    h << "  static constexpr int kParam_" << m.params[i].name << " = " << i << ";\n";
  h << "  // Coordinate indices (into q, qd, qdd).\n";
  for (int j = 0; j < na; ++j) h << "  static constexpr int kCoord_" << m.coord(j).name << " = " << j << ";\n";
  h << "  // Point indices (for point() and point_force_stiffness()).\n";
  for (std::size_t k = 0; k < m.points.size(); ++k)
    h << "  static constexpr int kPoint_" << m.points[k].name << " = " << k << ";\n";
  h << "\n  " << N << "();\n\n"
    << "  std::string_view name() const override;\n"
    << "  std::string_view description() const override;\n"
    << "  std::string_view generator_banner() const override;\n"
    << "  std::span<const roadvib::vehicle::ParameterInfo> parameter_info() const override;\n"
    << "  std::span<double> parameters() override;\n"
    << "  std::span<const double> parameters() const override;\n"
    << "  std::span<const roadvib::vehicle::CoordinateInfo> coordinates() const override;\n"
    << "  std::span<const roadvib::vehicle::PointInfo> points() const override;\n"
    << "  std::span<const roadvib::vehicle::ForceElementInfo> force_elements() const override;\n"
    << "  int n_free() const override { return kNumFree; }\n"
    << "  int n_imposed() const override { return kNumImposed; }\n"
    << "  double gravity() const override { return p_[kParam_g_m_s2]; }\n"
    << "  void imposed(double t, double* qi, double* qdi, double* qddi) const override;\n"
    << "  void residual(double t, const double* q, const double* qd, const double* qdd,\n"
    << "                double* r) const override;\n"
    << "  void jacobians(double t, const double* q, const double* qd, const double* qdd,\n"
    << "                 double* dr_dq, double* dr_dqd, double* dr_dqdd) const override;\n"
    << "  void point(int k, double t, const double* q, const double* qd,\n"
    << "             roadvib::vehicle::PointKinematics& out) const override;\n"
    << "  void point_force_stiffness(int k, double t, const double* q, const double F[3],\n"
    << "                             double* out) const override;\n"
    << "  double kinetic_energy(double t, const double* q, const double* qd) const override;\n"
    << "  double potential_energy(double t, const double* q) const override;\n\n"
    << " private:\n  double p_[kNumParameters];\n};\n\n"
    << "std::unique_ptr<roadvib::vehicle::MultibodyModel> make_" << N << "();\n\n"
    << "}  // namespace roadvib::models\n";
  g.header = h.str();

  // Source.
  std::ostringstream c;
  c << banner_comment << "#include \"roadvib/models/" << N << ".hpp\"\n\n"
    << "#include <cmath>\n#include <numbers>\n#include <stdexcept>\n#include <string>\n\n"
    << "namespace roadvib::models {\nnamespace {\n\n" << printer_helpers() << "\n";
  c << "constexpr roadvib::vehicle::ParameterInfo kParameters[] = {\n";
  for (const auto& p : m.params)
    c << "    {" << literal(p.name) << ", " << dbl(p.default_value) << ", " << literal(p.unit) << ",\n     "
      << literal(p.description) << ", " << literal(p.status) << "},\n";
  c << "};\n\nconstexpr roadvib::vehicle::CoordinateInfo kCoordinates[] = {\n";
  for (int j = 0; j < na; ++j)
    c << "    {" << literal(m.coord(j).name) << ", " << literal(m.coord(j).unit) << ", "
      << (m.coord(j).imposed ? "true" : "false") << "},\n";
  c << "};\n\n";
  if (!m.points.empty()) {
    c << "constexpr roadvib::vehicle::PointInfo kPoints[] = {\n";
    for (const auto& p : m.points) c << "    {" << literal(p.name) << ", " << literal(m.bodies[p.body].name) << "},\n";
    c << "};\n\n";
  }
  if (!m.forces.empty()) {
    c << "constexpr roadvib::vehicle::ForceElementInfo kForceElements[] = {\n";
    for (const auto& f : m.forces)
      c << "    {" << literal(f.type) << ", " << literal(f.name) << ", " << f.point_a << ", " << f.point_b << ", "
        << f.stiffness_param << ", " << f.damping_param << ", " << f.length_param << "},\n";
    c << "};\n\n";
  }
  c << "constexpr std::string_view kBanner = " << literal(g.banner) << ";\n\n}  // namespace\n\n";
  c << N << "::" << N << "() {\n"
    << "  for (int i = 0; i < kNumParameters; ++i) p_[i] = kParameters[i].default_value;\n}\n\n"
    << "std::string_view " << N << "::name() const { return kName; }\n"
    << "std::string_view " << N << "::description() const { return kDescription; }\n"
    << "std::string_view " << N << "::generator_banner() const { return kBanner; }\n"
    << "std::span<const roadvib::vehicle::ParameterInfo> " << N << "::parameter_info() const { return kParameters; }\n"
    << "std::span<double> " << N << "::parameters() { return p_; }\n"
    << "std::span<const double> " << N << "::parameters() const { return p_; }\n"
    << "std::span<const roadvib::vehicle::CoordinateInfo> " << N << "::coordinates() const { return kCoordinates; }\n"
    << "std::span<const roadvib::vehicle::PointInfo> " << N << "::points() const { return "
    << (m.points.empty() ? "{}" : "kPoints") << "; }\n"
    << "std::span<const roadvib::vehicle::ForceElementInfo> " << N << "::force_elements() const { return "
    << (m.forces.empty() ? "{}" : "kForceElements") << "; }\n\n";
  c << body.str();
  c << "std::unique_ptr<roadvib::vehicle::MultibodyModel> make_" << N << "() { return std::make_unique<" << N
    << ">(); }\n\n}  // namespace roadvib::models\n";
  g.source = c.str();
  return g;
}

}  // namespace roadvib::codegen
