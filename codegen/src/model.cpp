// The description vocabulary (model.hpp): collects parameters, coordinates, bodies, points and force
// elements, and checks each call, recording errors with the description's file and line.
#include "roadvib/codegen/model.hpp"

#include <cmath>
#include <regex>
#include <set>

#include "roadvib/codegen/model_data.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::codegen {
namespace {

// Names the generated C++ uses itself (function arguments, temporaries, helpers).
bool reserved(const std::string& n) {
  static const std::set<std::string> words = {"t", "q", "qd", "qdd", "r", "k", "F", "out", "p_", "qi",
                                              "qdi", "qddi", "sq", "cube", "ipow", "dr_dq", "dr_dqd",
                                              "dr_dqdd", "kinetic_J", "potential_J", "std", "int", "double",
                                              "const", "return"};
  static const std::regex temp("t[0-9]+");
  return words.count(n) || std::regex_match(n, temp) || n.rfind("q_", 0) == 0 || n.rfind("qd_", 0) == 0 ||
         n.rfind("qdd_", 0) == 0 || n.rfind("kParam", 0) == 0;
}

}  // namespace

Model::Model(std::string name, std::string description, Loc loc) : d_(std::make_unique<ModelData>()) {
  d_->name = std::move(name);
  d_->description = std::move(description);
  d_->file = loc.file_name();
  d_->line = static_cast<int>(loc.line());
  ground_.reset(new Body("ground", -1, this));
  static const std::regex ident("[A-Za-z][A-Za-z0-9_]*");
  if (!std::regex_match(d_->name, ident)) error("model", "name '" + d_->name + "' is not a C++ identifier", loc);
  if (d_->description.empty()) error(d_->name, "the description string is empty", loc);
  // Gravity (along -z) is always a parameter, so the runtime can report and change it.
  d_->params.push_back({"g_m_s2", "m/s^2", "gravity acceleration, acting along -z", "source", 9.81,
                        GiNaC::realsymbol("g_m_s2")});
}

Model::~Model() = default;

const std::vector<std::string>& Model::errors() const { return d_->errors; }

void Model::error(const std::string& item, const std::string& message, const Loc& loc) {
  error_at(item, message, loc.file_name(), static_cast<int>(loc.line()));
}

void Model::error_at(const std::string& item, const std::string& message, const std::string& file, int line) {
  d_->errors.push_back(InputError(item, message, file, line).what());
  d_->error_items.push_back({item, message, file, line});
}

bool Model::check_name(const std::string& kind, const std::string& name, const Loc& loc) {
  static const std::regex ident("[A-Za-z][A-Za-z0-9_]*");
  if (!std::regex_match(name, ident)) {
    error(kind + " '" + name + "'", "the name must be a C++ identifier (letters, digits, '_')", loc);
    return false;
  }
  auto taken = [&](const auto& v) {
    for (const auto& x : v)
      if (x.name == name) return true;
    return false;
  };
  bool dup = false;
  if (kind == "parameter" || kind == "coordinate") {
    dup = taken(d_->params) || taken(d_->free) || taken(d_->imposed);
    if (kind == "parameter" && reserved(name)) {
      error("parameter '" + name + "'", "the name is reserved by the generated code", loc);
      return false;
    }
  } else if (kind == "body") {
    dup = taken(d_->bodies) || name == "ground";
  } else if (kind == "point") {
    dup = taken(d_->points);
  } else {
    dup = taken(d_->forces);
  }
  if (dup) error(kind + " '" + name + "'", "the name is already used", loc);
  return !dup;
}

// Every symbol of e must be a parameter, or (if allowed) a coordinate or the time.
bool Model::check_symbols(const std::string& item, const Expr& e, bool coords, bool time, const Loc& loc) {
  bool ok = true;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
    bool known = false;
    for (const auto& p : d_->params) known = known || it->is_equal(p.sym);
    if (coords)
      for (int j = 0; j < d_->n_all(); ++j) known = known || it->is_equal(d_->coord(j).q);
    if (time) known = known || it->is_equal(d_->t);
    if (!known) {
      std::ostringstream s;
      s << *it;
      error(item, "uses '" + s.str() + "', which is not " +
                      (coords ? "a parameter, coordinate or the time" : time ? "a parameter or the time" : "a parameter") +
                      " of this model",
            loc);
      ok = false;
    }
  }
  return ok;
}

double Model::default_value(const Expr& e) const {
  GiNaC::exmap m;
  for (const auto& p : d_->params) m[p.sym] = p.default_value;
  GiNaC::ex v = GiNaC::evalf(e.subs(m));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    return std::nan("");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

Expr Model::parameter(const std::string& name, double default_value, const std::string& unit,
                      const std::string& description, const std::string& status, Loc loc) {
  GiNaC::realsymbol s(name);
  if (!check_name("parameter", name, loc)) return s;
  const std::string item = "parameter '" + name + "'";
  if (!std::isfinite(default_value)) error(item, "the default value is not finite", loc);
  if (unit.empty()) error(item, "the unit is empty (use \"1\" for a dimensionless parameter)", loc);
  if (description.empty()) error(item, "the description is empty", loc);
  if (status != "seed" && status != "source" && status != "representative")
    error(item, "status '" + status + "' is not one of seed, source, representative", loc);
  d_->params.push_back({name, unit, description, status, default_value, s});
  return s;
}

Expr Model::free(const std::string& name, const std::string& unit, Loc loc) {
  GiNaC::realsymbol q("q_" + name), qd("qd_" + name), qdd("qdd_" + name);
  if (!check_name("coordinate", name, loc)) return q;
  if (unit != "m" && unit != "rad") error("coordinate '" + name + "'", "unit '" + unit + "' is not m or rad", loc);
  d_->free.push_back({name, unit, false, q, qd, qdd, 0});
  return q;
}

Expr Model::imposed(const std::string& name, const std::string& unit, const Expr& expression, Loc loc) {
  GiNaC::realsymbol q("q_" + name), qd("qd_" + name), qdd("qdd_" + name);
  if (!check_name("coordinate", name, loc)) return q;
  const std::string item = "coordinate '" + name + "'";
  if (unit != "m" && unit != "rad") error(item, "unit '" + unit + "' is not m or rad", loc);
  // Earlier imposed coordinates may appear: replace them by their own explicit expressions.
  GiNaC::exmap earlier;
  for (const auto& c : d_->imposed) earlier[c.q] = c.expression;
  GiNaC::ex e = expression.subs(earlier);
  for (const auto& c : d_->free)
    if (e.has(c.q)) error(item, "an imposed coordinate cannot depend on the free coordinate '" + c.name + "'", loc);
  check_symbols(item, e, false, true, loc);
  d_->imposed.push_back({name, unit, true, q, qd, qdd, e});
  return q;
}

Expr Model::time() const { return d_->t; }
Expr Model::gravity() const { return d_->params.front().sym; }

const Body& Model::body(const std::string& name, const Expr& mass_kg, const Inertia& inertia, const Body& parent,
                        const Transform& transform, Loc loc) {
  const int index = static_cast<int>(d_->bodies.size());
  const std::string item = "body '" + name + "'";
  bool ok = check_name("body", name, loc);
  if (parent.owner() != this) {
    error(item, "the parent body belongs to another model", loc);
    ok = false;
  }
  if (check_symbols(item + " mass", mass_kg, false, false, loc)) {
    const double m = default_value(mass_kg);
    if (!(m > 0)) error(item, "the mass must be positive (default value " + std::to_string(m) + " kg)", loc);
  }
  const std::array<std::pair<const char*, Expr>, 6> comps = {{{"Ixx", inertia.xx}, {"Iyy", inertia.yy},
                                                               {"Izz", inertia.zz}, {"Ixy", inertia.xy},
                                                               {"Ixz", inertia.xz}, {"Iyz", inertia.yz}}};
  for (int i = 0; i < 6; ++i) {
    const std::string it = item + " inertia " + comps[i].first;
    if (!check_symbols(it, comps[i].second, false, false, loc)) continue;
    const double v = default_value(comps[i].second);
    if (i < 3 && !(v >= 0)) error(it, "a principal moment must be >= 0 (default value " + std::to_string(v) + ")", loc);
  }
  for (const auto& f : transform.factors())
    for (const auto& a : f.args) check_symbols(item + " transformation", a, true, true, loc);
  if (ok) d_->bodies.push_back({name, mass_kg, inertia, parent.index(), transform});
  handles_.push_back(std::unique_ptr<Body>(new Body(name, ok ? index : -2, this)));
  return *handles_.back();
}

void Model::point(const std::string& name, const Body& body, const std::array<Expr, 3>& local_m, Loc loc) {
  const std::string item = "point '" + name + "'";
  bool ok = check_name("point", name, loc);
  if (body.owner() != this || body.index() < -1) {
    error(item, "body '" + body.name() + "' is not a valid body of this model", loc);
    ok = false;
  }
  for (const auto& a : local_m) ok = check_symbols(item + " local coordinates", a, false, false, loc) && ok;
  if (ok) d_->points.push_back({name, body.index(), local_m});
}

int Model::find_point(const std::string& item, const std::string& point, const Loc& loc) {
  for (std::size_t i = 0; i < d_->points.size(); ++i)
    if (d_->points[i].name == point) return static_cast<int>(i);
  error(item, "unknown point '" + point + "' (declare it with point() first)", loc);
  return -1;
}

// Index of the parameter that e is; its default must be >= 0 (> 0 if positive).
int Model::param_of(const std::string& item, const std::string& role, const Expr& e, bool positive, const Loc& loc) {
  for (std::size_t i = 0; i < d_->params.size(); ++i) {
    if (!e.is_equal(d_->params[i].sym)) continue;
    const double v = d_->params[i].default_value;
    if (positive ? !(v > 0) : !(v >= 0))
      error(item, role + " '" + d_->params[i].name + "' must be " + (positive ? "> 0" : ">= 0") +
                      " (default value " + std::to_string(v) + ")",
            loc);
    return static_cast<int>(i);
  }
  std::ostringstream s;
  s << e;
  error(item, role + " '" + s.str() + "' must be a parameter of this model", loc);
  return -1;
}

void Model::spring_damper(const std::string& name, const std::string& point_a, const std::string& point_b,
                          const Expr& k, const Expr& c, const Expr& l0, Loc loc) {
  const std::string item = "force element '" + name + "'";
  bool ok = check_name("force element", name, loc);
  const int a = find_point(item, point_a, loc), b = find_point(item, point_b, loc);
  if (a >= 0 && a == b) error(item, "both ends are the point '" + point_a + "'", loc);
  const int ik = param_of(item, "stiffness", k, false, loc), ic = param_of(item, "damping", c, false, loc);
  const int il = param_of(item, "free length", l0, true, loc);
  if (ok && a >= 0 && b >= 0 && a != b && ik >= 0 && ic >= 0 && il >= 0)
    d_->forces.push_back({"spring_damper", name, a, b, ik, ic, il});
}

void Model::tyre(const std::string& name, const std::string& wheel_centre, const Expr& k, const Expr& c,
                 const Expr& R0, Loc loc) {
  const std::string item = "force element '" + name + "'";
  bool ok = check_name("force element", name, loc);
  const int a = find_point(item, wheel_centre, loc);
  const int ik = param_of(item, "stiffness", k, true, loc), ic = param_of(item, "damping", c, false, loc);
  const int il = param_of(item, "unloaded radius", R0, true, loc);
  if (ok && a >= 0 && ik >= 0 && ic >= 0 && il >= 0) d_->forces.push_back({"tyre", name, a, -1, ik, ic, il});
}

void Model::user(const std::string& name, const std::string& point_a, const std::string& point_b, Loc loc) {
  const std::string item = "force element '" + name + "'";
  bool ok = check_name("force element", name, loc);
  const int a = find_point(item, point_a, loc);
  const int b = point_b.empty() ? -1 : find_point(item, point_b, loc);
  if (ok && a >= 0 && (point_b.empty() || b >= 0)) d_->forces.push_back({"user", name, a, b, -1, -1, -1});
}

}  // namespace roadvib::codegen
