# Green's functions of x-invariant roads: the HDF5 container (round trip, layout, refused and damaged files),
# and what later test files of this folder add.
# HDF5::HDF5: found (GLOBAL) in runtime/CMakeLists.txt.
file(GLOB test_green_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
roadvib_add_gtest(test_green SOURCES ${test_green_sources} LIBS roadvib_green HDF5::HDF5 LABELS green)
