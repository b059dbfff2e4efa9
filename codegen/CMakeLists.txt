# roadvib_codegen: the EasyDyn-style symbolic generator over GiNaC. Description programs (models/*.cpp)
# link it; the generated models do not (they only need runtime/include/roadvib/vehicle/multibody_model.hpp).
# roadvib_codegen_elements: the finite element kernel generator (src/elements/) over the same printer; a
# library of its own so that a vehicle model's generator does not compile it.
add_library(roadvib_codegen STATIC src/model.cpp src/derive.cpp src/printer.cpp src/emit.cpp src/main.cpp)
target_include_directories(roadvib_codegen PUBLIC include)
target_link_libraries(roadvib_codegen PUBLIC PkgConfig::GINAC PRIVATE roadvib_common CLI11::CLI11)
target_compile_definitions(roadvib_codegen PUBLIC ROADVIB_VERSION="${ROADVIB_VERSION}")
roadvib_warnings(roadvib_codegen)

add_library(roadvib_codegen_elements STATIC
  src/elements/element_def.cpp src/elements/quadrature.cpp src/elements/kernel_emit.cpp src/elements/generate.cpp)
target_link_libraries(roadvib_codegen_elements PUBLIC roadvib_codegen PRIVATE roadvib_common CLI11::CLI11)
roadvib_warnings(roadvib_codegen_elements)
