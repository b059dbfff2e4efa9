// Registry of the generated vehicle models (the generated factories make_NAME()).
#include "registry.hpp"

#include "roadvib/common/error.hpp"
#include "roadvib/models/car_3d.hpp"
#include "roadvib/models/city_bus_3d.hpp"
#include "roadvib/models/pendulum.hpp"
#include "roadvib/models/quarter_car.hpp"
#include "roadvib/models/truck_2d.hpp"
#include "roadvib/models/truck_3axle_2d.hpp"
#include "roadvib/models/truck_3axle_3d.hpp"
#include "roadvib/models/truck_3d.hpp"

namespace roadvib::models {

namespace {
struct Entry {
  const char* name;
  std::unique_ptr<vehicle::MultibodyModel> (*make)();
};
const Entry kModels[] = {
    {"truck_2d", &make_truck_2d},
    {"quarter_car", &make_quarter_car},
    {"truck_3axle_2d", &make_truck_3axle_2d},
    {"pendulum", &make_pendulum},
    {"truck_3d", &make_truck_3d},
    {"truck_3axle_3d", &make_truck_3axle_3d},
    {"city_bus_3d", &make_city_bus_3d},
    {"car_3d", &make_car_3d},
};
}  // namespace

std::vector<std::string> model_names() {
  std::vector<std::string> n;
  for (const auto& e : kModels) n.push_back(e.name);
  return n;
}

std::unique_ptr<vehicle::MultibodyModel> make_model(const std::string& name) {
  for (const auto& e : kModels)
    if (name == e.name) return e.make();
  std::string list;
  for (const auto& e : kModels) list += std::string(list.empty() ? "" : ", ") + e.name;
  throw InputError("--model", "unknown model '" + name + "' (known: " + list + ")");
}

}  // namespace roadvib::models
