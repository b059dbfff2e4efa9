// Helpers shared by the vehicle tests: the flat-road case, a prepared vehicle from a case, a parameter.
#pragma once

#include <memory>

#include "registry.hpp"
#include "roadvib/vehicle/vehicle_case.hpp"

namespace roadvib::test {

struct Setup {
  std::unique_ptr<vehicle::MultibodyModel> model;
  vehicle::PreparedVehicle pv;
};

inline Setup prepare(const vehicle::VehicleCase& c) {
  Setup s;
  s.model = models::make_model(c.model);
  s.pv = vehicle::prepare_vehicle(*s.model, c);
  return s;
}

/// The validation truck with point-follower tyres on a flat road, no progress line: the base of the
/// analyses' tests (static equilibrium, modes, free vibration).
inline vehicle::VehicleCase flat_point_case() {
  vehicle::VehicleCase c;
  c.tyre = "point";
  c.road.kind = "flat";
  c.progress = false;
  return c;
}

inline double param(const vehicle::MultibodyModel& m, const char* name) {
  int i = m.parameter_index(name);
  if (i < 0) throw std::runtime_error(std::string("no parameter ") + name);
  return m.parameters()[i];
}

}  // namespace roadvib::test
