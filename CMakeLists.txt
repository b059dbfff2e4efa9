# roadvib: ground vibration from a heavy vehicle crossing a road obstacle.
# Top-level build: common utilities, the GiNaC code generator, generated vehicle models,
# the runtime (vehicle and ground steps, post-processing), the CGAL mesher, the pipeline stages, examples,
# tests, benchmarks.
cmake_minimum_required(VERSION 3.25)
project(roadvib VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROADVIB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ROADVIB_BUILD_MESHER "Build the CGAL ground mesher" ON)
option(ROADVIB_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(ROADVIB_MPI "Build the ground step's MPI domain decomposition where MPI (Open MPI) is found" ON)
option(ROADVIB_NATIVE "Compile the spectral-element kernels for this machine's processor (-march=native; OFF for a
binary that must run on other processors)" ON)
# Vehicle models (cmake/RoadvibModels.cmake): every NAME.cpp of models/ and of the ROADVIB_USER_MODELS folders.
option(ROADVIB_SHIPPED_MODELS "Generate the models of models/ (OFF: only those of ROADVIB_USER_MODELS)" ON)
set(ROADVIB_USER_MODELS "" CACHE STRING
    "Folders (a ;-list) whose every NAME.cpp is a vehicle model description (relative folders: from the source folder)")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RoadvibWarnings)
include(RoadvibModels)
include(RoadvibElementKernels)
include(RoadvibPrograms)

if(ROADVIB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  # GCC 12 reports false -Wmaybe-uninitialized in libstdc++'s std::function / std::regex (used by CLI11)
  # only when the sanitizers instrument them.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

# Version string compiled into every program and written into every output.
set(ROADVIB_VERSION ${PROJECT_VERSION})
set(ROADVIB_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the project root")

add_subdirectory(common)
add_subdirectory(codegen)
add_subdirectory(models)
add_subdirectory(elements)
add_subdirectory(runtime)
include(tests/reference/library.cmake)
if(ROADVIB_BUILD_MESHER)
  add_subdirectory(mesher)
endif()
add_subdirectory(stages)
add_subdirectory(examples)
add_subdirectory(bench)
if(ROADVIB_BUILD_TESTS AND NOT ROADVIB_SHIPPED_MODELS)
  # The suite runs the shipped models by name (the validation truck, the quarter car...).
  message(STATUS "tests: not built, they need the shipped models (ROADVIB_SHIPPED_MODELS is OFF)")
elseif(ROADVIB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
