// The description vocabulary of roadvib's EasyDyn-style generator (Verlinden et al., EasyDyn, U. Mons):
// named parameters, free and imposed coordinates, bodies each placed by ONE homogeneous transformation
// from its parent (a product of translate / rot_x / rot_y / rot_z factors), points on bodies and the
// force-element table. A description program models/NAME.cpp builds a Model and returns m.main(argc, argv),
// which derives the equations (derive.hpp) and writes NAME.hpp / NAME.cpp (emit.hpp).
//
// Description errors (unknown point, negative mass, duplicate name...) do not throw: they are collected
// with the description's file and line, and main() prints them all and exits non-zero without writing.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <memory>
#include <source_location>
#include <string>
#include <vector>

namespace roadvib::codegen {

/// A symbolic expression (GiNaC): parameters, coordinates, time and numbers combine with + - * /.
using Expr = GiNaC::ex;
using Loc = std::source_location;

/// Inertia tensor at the centre of mass, in the body frame, kg m^2.
struct Inertia {
  Expr xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
  static Inertia diagonal(Expr ixx, Expr iyy, Expr izz) { return {ixx, iyy, izz, 0, 0, 0}; }
  static Inertia full(Expr ixx, Expr iyy, Expr izz, Expr ixy, Expr ixz, Expr iyz) {
    return {ixx, iyy, izz, ixy, ixz, iyz};
  }
};

/// A homogeneous transformation as a product of elementary factors, applied left to right
/// (T = T1 * T2 * ...: the frame is first moved by T1, then by T2 expressed in the moved frame).
class Transform {
 public:
  enum class Kind { translate, rot_x, rot_y, rot_z };
  struct Factor {
    Kind kind;
    std::array<Expr, 3> args;  // translate: (x, y, z); rotations: (angle, 0, 0)
  };
  Transform() = default;  // identity
  static Transform translate(Expr x, Expr y, Expr z) { return Transform({Kind::translate, {x, y, z}}); }
  static Transform rot_x(Expr angle_rad) { return Transform({Kind::rot_x, {angle_rad, 0, 0}}); }
  static Transform rot_y(Expr angle_rad) { return Transform({Kind::rot_y, {angle_rad, 0, 0}}); }
  static Transform rot_z(Expr angle_rad) { return Transform({Kind::rot_z, {angle_rad, 0, 0}}); }
  Transform operator*(const Transform& o) const {
    Transform r = *this;
    r.factors_.insert(r.factors_.end(), o.factors_.begin(), o.factors_.end());
    return r;
  }
  const std::vector<Factor>& factors() const { return factors_; }

 private:
  explicit Transform(Factor f) : factors_{std::move(f)} {}
  std::vector<Factor> factors_;
};

/// A body handle returned by Model::body() (or Model::ground()); index -1 is the ground.
class Body {
 public:
  const std::string& name() const { return name_; }
  int index() const { return index_; }
  const void* owner() const { return owner_; }

 private:
  friend class Model;
  Body(std::string name, int index, const void* owner) : name_(std::move(name)), index_(index), owner_(owner) {}
  std::string name_;
  int index_;
  const void* owner_;
};

struct ModelData;  // model_data.hpp

class Model {
 public:
  /// name: a C++ identifier, the class name of the generated model (and models/NAME.cpp).
  Model(std::string name, std::string description, Loc loc = Loc::current());
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  /// A named parameter (name with unit suffix, SI default, unit, one-line description, status
  /// "seed" / "source" / "representative"). Returns its symbol. g_m_s2 = 9.81 exists already.
  Expr parameter(const std::string& name, double default_value, const std::string& unit,
                 const std::string& description, const std::string& status, Loc loc = Loc::current());
  /// A free (integrated) coordinate, unit "m" or "rad". Returns its symbol q.
  Expr free(const std::string& name, const std::string& unit, Loc loc = Loc::current());
  /// An imposed coordinate q = expression(t, parameters, earlier imposed coordinates). Returns its symbol q.
  Expr imposed(const std::string& name, const std::string& unit, const Expr& expression, Loc loc = Loc::current());
  /// The time symbol t, s.
  Expr time() const;
  /// The gravity parameter g_m_s2 (acts along -z).
  Expr gravity() const;
  const Body& ground() const { return *ground_; }

  /// A rigid body: mass (kg), inertia at the centre of mass in the body frame, parent, and the
  /// transformation from the parent frame. The body frame origin is the centre of mass.
  const Body& body(const std::string& name, const Expr& mass_kg, const Inertia& inertia, const Body& parent,
                   const Transform& transform, Loc loc = Loc::current());
  /// A named point fixed on a body, at local coordinates (m) in the body frame.
  void point(const std::string& name, const Body& body, const std::array<Expr, 3>& local_m,
             Loc loc = Loc::current());
  /// Linear spring-damper between two points; k, c, l0 must be parameters.
  void spring_damper(const std::string& name, const std::string& point_a, const std::string& point_b,
                     const Expr& k, const Expr& c, const Expr& l0, Loc loc = Loc::current());
  /// Tyre-road contact at a wheel-centre point; k, c, R0 must be parameters.
  void tyre(const std::string& name, const std::string& wheel_centre, const Expr& k, const Expr& c, const Expr& R0,
            Loc loc = Loc::current());
  /// A user force element resolved by name in the runtime (point_b may be empty).
  void user(const std::string& name, const std::string& point_a, const std::string& point_b = {},
            Loc loc = Loc::current());

  /// Value of an expression at the default parameter values (t = 0 and coordinates 0 are not allowed).
  double default_value(const Expr& e) const;

  /// Command line: --out-dir DIR (required). Derives, prints a summary, writes DIR/NAME.hpp and DIR/NAME.cpp.
  /// --description-file PATH (the build passes it): the description's real path, named in the error
  /// messages instead of the compiler's spelling of it; its file name must be NAME.cpp.
  /// Returns the process exit status: 0, or 1 after printing every description error.
  int main(int argc, char** argv);

  /// Description errors collected so far ("FILE:LINE: ITEM: MESSAGE").
  const std::vector<std::string>& errors() const;
  const ModelData& data() const { return *d_; }

 private:
  void error(const std::string& item, const std::string& message, const Loc& loc);
  void error_at(const std::string& item, const std::string& message, const std::string& file, int line);
  bool check_name(const std::string& kind, const std::string& name, const Loc& loc);
  bool check_symbols(const std::string& item, const Expr& e, bool coords, bool time, const Loc& loc);
  int find_point(const std::string& item, const std::string& point, const Loc& loc);
  int param_of(const std::string& item, const std::string& role, const Expr& e, bool positive, const Loc& loc);

  std::unique_ptr<ModelData> d_;
  std::unique_ptr<Body> ground_;
  std::vector<std::unique_ptr<Body>> handles_;  // stable references for body()
};

}  // namespace roadvib::codegen
