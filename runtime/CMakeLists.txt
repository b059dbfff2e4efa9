# The runtime, in layers (each its own library, MFEM-style):
#   roadvib_road    road profiles (height and slope)
#   roadvib_tyre    tyre-road contact models over a profile
#   roadvib_vehicle integration of generated multibody models with force elements
#   roadvib_fem     the ground step's finite element core (materials, CHOLMOD, time stepping)
#   roadvib_ground  what the two ground routes share: layers and their option text, the Ricker source,
#                   receivers and receivers.csv, the resolution report
#   roadvib_sem, roadvib_hemisphere  the two ground routes (spectral-element box; tetrahedra of the mesher)
#   roadvib_curved_sem  curved spectral elements on the mesher's hexahedral hemisphere
function(roadvib_runtime_layer name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC roadvib_common Eigen3::Eigen fmt::fmt ${ARGN})
  roadvib_warnings(${name})
endfunction()

roadvib_runtime_layer(roadvib_road road)
roadvib_runtime_layer(roadvib_tyre tyre roadvib_road)
find_package(nlohmann_json REQUIRED)
roadvib_runtime_layer(roadvib_vehicle vehicle roadvib_tyre roadvib_vehicle_api nlohmann_json::nlohmann_json)

# Ground step (FEM): CHOLMOD from SuiteSparse (Debian 12 ships no CMake package for it).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
roadvib_runtime_layer(roadvib_fem fem ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
target_include_directories(roadvib_fem SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
roadvib_runtime_layer(roadvib_ground ground roadvib_fem)
# Ground step on a box of spectral elements (explicit, matrix-free; no mesher needed), threads by OpenMP.
find_package(OpenMP REQUIRED COMPONENTS CXX)
roadvib_runtime_layer(roadvib_sem sem roadvib_fem roadvib_ground OpenMP::OpenMP_CXX)
# The stiffness product and the leapfrog passes, vectorised for this processor (bench_sem_kernel prints the
# effect); the rest of the project stays portable.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native ROADVIB_HAS_MARCH_NATIVE)
if(ROADVIB_NATIVE AND ROADVIB_HAS_MARCH_NATIVE)
  target_compile_options(roadvib_sem PRIVATE -march=native)
  # Eigen's AVX-512 packet transpose trips GCC 12's false uninitialized warnings inside GCC's own intrinsics
  # headers (GCC bug 105593, fixed in GCC 13), in the files that use Eigen here: the element kernel's small
  # matrix products (the box and its perfectly matched layer) and a small eigenproblem. Silenced for those files only.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/sem/elastic_box.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/src/sem/moving_load.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/src/sem/perfectly_matched_layer.cpp
                                PROPERTIES COMPILE_OPTIONS "-Wno-uninitialized;-Wno-maybe-uninitialized")
  endif()
endif()
# The box split over processes (MPI): the slabs' halo exchange and reductions. Optional: without MPI the
# project builds and runs on one process (ROADVIB_HAS_MPI tells the programs which).
set(ROADVIB_HAS_MPI OFF)
if(ROADVIB_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    roadvib_runtime_layer(roadvib_mpi mpi roadvib_sem MPI::MPI_CXX)
    target_compile_definitions(roadvib_mpi PUBLIC ROADVIB_HAS_MPI=1)
    set(ROADVIB_HAS_MPI ON)
  endif()
endif()
set(ROADVIB_HAS_MPI ${ROADVIB_HAS_MPI} PARENT_SCOPE)
message(STATUS "roadvib: MPI domain decomposition: ${ROADVIB_HAS_MPI}")
# Ground step over the mesher's GroundMesh: assembly, absorbing ring, receivers, point-load mode.
if(ROADVIB_BUILD_MESHER)
  roadvib_runtime_layer(roadvib_hemisphere hemisphere roadvib_fem roadvib_ground roadvib_element_kernels
                        roadvib_mesher)
  # Curved spectral elements on the mesher's hexahedral hemisphere (explicit, matrix-free), threads by OpenMP.
  roadvib_runtime_layer(roadvib_curved_sem curved_sem roadvib_sem roadvib_ground roadvib_mesher OpenMP::OpenMP_CXX)
  if(ROADVIB_NATIVE AND ROADVIB_HAS_MARCH_NATIVE)
    target_compile_options(roadvib_curved_sem PRIVATE -march=native)
  endif()
endif()
# Post-processing of receiver histories: filters, PPV, spectra (FFTW), DIN 4150 values.
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
roadvib_runtime_layer(roadvib_post post PkgConfig::FFTW3)
# Green's functions of x-invariant roads: impulse runs per wheel track, their HDF5 cache, convolution.
# FindHDF5 probes its C component with a C try_compile, so C must be enabled (the project is CXX-only);
# GLOBAL lets tests/green link HDF5::HDF5 too (their checks read and write files with the C API).
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C GLOBAL)
roadvib_runtime_layer(roadvib_green green roadvib_sem roadvib_post PkgConfig::FFTW3)
target_link_libraries(roadvib_green PRIVATE HDF5::HDF5)
