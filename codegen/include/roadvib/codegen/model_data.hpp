// The checked content of a model description, as collected by Model (model.hpp) and read by the
// derivation (derive.hpp) and the C++ emitter (emit.hpp). Coordinates are stored free first, then imposed.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "roadvib/codegen/model.hpp"

namespace roadvib::codegen {

struct ParameterDef {
  std::string name, unit, description, status;
  double default_value;
  GiNaC::realsymbol sym;
};

struct CoordinateDef {
  std::string name, unit;
  bool imposed;
  GiNaC::realsymbol q, qd, qdd;  // position, velocity, acceleration symbols
  GiNaC::ex expression;          // imposed only: explicit function of t and parameters
};

struct BodyDef {
  std::string name;
  GiNaC::ex mass;
  Inertia inertia;
  int parent;  // -1: ground
  Transform transform;
};

struct PointDef {
  std::string name;
  int body;
  std::array<GiNaC::ex, 3> local;
};

struct ForceDef {
  std::string type, name;
  int point_a, point_b;
  int stiffness_param, damping_param, length_param;  // -1 where unused
};

/// A description error as recorded (formatted as "FILE:LINE: ITEM: MESSAGE" by Model::errors()).
struct DescriptionError {
  std::string item, message, file;
  int line;
};

struct ModelData {
  std::string name, description;
  std::string file;  // the description file as the compiler named it (the Model's construction site)
  int line = 0;      // the line of the Model's construction
  GiNaC::realsymbol t{"t"};
  std::vector<ParameterDef> params;
  std::vector<CoordinateDef> free, imposed;  // all coordinates: free[0..nf), then imposed
  std::vector<BodyDef> bodies;
  std::vector<PointDef> points;
  std::vector<ForceDef> forces;
  std::vector<std::string> errors;           // formatted, in the order found
  std::vector<DescriptionError> error_items;  // the same errors, unformatted (main() may rename the file)

  int n_free() const { return static_cast<int>(free.size()); }
  int n_imposed() const { return static_cast<int>(imposed.size()); }
  int n_all() const { return n_free() + n_imposed(); }
  /// Coordinate j of the full vector (free first, then imposed).
  const CoordinateDef& coord(int j) const { return j < n_free() ? free[j] : imposed[j - n_free()]; }
};

}  // namespace roadvib::codegen
