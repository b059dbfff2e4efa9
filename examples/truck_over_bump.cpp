// truck_over_bump: the vehicle step of roadvib (paper section 2). A generated multibody model of the
// truck rolls at constant speed over a road obstacle; the output is the tyre-road contact force history
// of every wheel and every axle (static plus dynamic part), the input of the ground step.
//
// Sample run (the validation case: the half-truck at 30 km/h over the 1.7 m x 54 mm plateau):
//
//   $ ./build/default/examples/truck_over_bump --out results/validation
//   axle 1: static load 46.6 kN, peak dynamic force ... kN
//   ...
//   wrote results/validation/contact_forces.csv (+ body_motion.csv, parameters.csv, modes.csv,
//   vehicle_summary.json, resolved_case.toml, contact_forces.png)
//
// `--list-models` lists the models of the build (one line each: description, coordinates, tyres),
// `--list-params` the parameters of the one --model names.
//
// Every option can also come from a TOML case file (--case FILE): the keys are the option names in
// snake_case (speed_kmh = 60.0, obstacle = "half-sine", ...), model parameters go in a [parameters] table.
// The stage itself (schema and run) is stages/vehicle.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>

#include "model_list.hpp"
#include "roadvib/common/program.hpp"
#include "vehicle_stage.hpp"

int main(int argc, char** argv) {
  using namespace roadvib;
  stages::VehicleStageCase c;
  Schema schema("truck_over_bump", "vehicle");
  stages::vehicle_schema(schema, c);
  bool list_params = false, list_models = false, quiet = false;
  return stage_main(
      "truck_over_bump",
      "roadvib truck_over_bump: a vehicle crossing a road obstacle at constant speed (vehicle step).\n"
      "Writes DIR/contact_forces.csv (t_s; per axle x_axle{i}_m, F_static_axle{i}_N, F_dynamic_axle{i}_N, "
      "F_axle{i}_N, Fx_axle{i}_N, contact_axle{i}; per wheel x_wheel{j}_m, y_wheel{j}_m, F_static_wheel{j}_N, "
      "F_dynamic_wheel{j}_N, F_wheel{j}_N, Fx_wheel{j}_N, contact_wheel{j}), body motions, parameters, modes and a "
      "PNG plot.",
      argc, argv, schema,
      [&](CLI::App& app) {
        app.add_flag("--list-params", list_params, "list the model's parameters with defaults, units and status, then exit");
        app.add_flag("--list-models", list_models,
                     "list the models of this build (" + stages::model_names_text() +
                         "), one line each: description, coordinates, tyres; then exit");
        app.add_flag("--no-progress", quiet, "no progress line");
      },
      [&] {
        if (list_models) return std::printf("%s", stages::model_list().c_str()), 0;
        if (list_params) return std::printf("%s", stages::model_parameter_list(c.vehicle.model).c_str()), 0;
        c.vehicle.progress = !quiet;
        vehicle::ItemOrigin origin;
        for (const auto& [n, v] : c.vehicle.parameters)
          if (int line = schema.line_of("parameters", n); line > 0)
            origin["parameters." + n] = fmt::format("{}:{}", schema.case_file(), line);
        stages::run_vehicle_stage(c, origin);
        return 0;
      });
}
