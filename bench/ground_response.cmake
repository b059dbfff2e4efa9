# Ground-step benchmark: the paper's ground model at 50 Hz under the truck's loads (runs the stage executables).
if(TARGET roadvib_sem)
  find_package(nlohmann_json REQUIRED)
  roadvib_add_bench(bench_ground_response SOURCES ground_response_bench.cpp stage_runner.cpp
                    LIBS CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
  add_dependencies(bench_ground_response truck_over_bump ground_response)
endif()
