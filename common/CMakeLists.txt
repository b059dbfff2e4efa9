# roadvib_common: errors, staged output directories, CSV, progress line, interrupts, PNG plots, resources (memory, time)
# and the estimates of what a run will take.
find_package(nlohmann_json REQUIRED)
add_library(roadvib_common STATIC
  src/error.cpp src/output_dir.cpp src/csv.cpp src/progress.cpp src/interrupt.cpp src/plot.cpp src/schema.cpp src/program.cpp src/vtk_series.cpp src/resources.cpp
  src/estimate.cpp src/text_key.cpp)
target_include_directories(roadvib_common PUBLIC include)
target_compile_definitions(roadvib_common PUBLIC ROADVIB_VERSION="${ROADVIB_VERSION}")
roadvib_warnings(roadvib_common)
target_link_libraries(roadvib_common PUBLIC CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus)
