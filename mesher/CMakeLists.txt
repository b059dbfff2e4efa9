# roadvib_mesher: the CGAL-built hemispherical ground model. CGAL stays inside interior_cgal.cpp;
# the other sources (shell, road, ties, quality, VTU, JSON, TOML) are plain C++. Reference elements, shape
# functions and det J come from the generated kernels (roadvib_element_kernels, elements/ is added first).
find_package(CGAL REQUIRED)
option(ROADVIB_MESHER_PARALLEL "CGAL Mesh_3 Parallel_tag through TBB (libtbb-dev), used with --parallel" ON)
add_library(roadvib_mesher_cgal STATIC src/interior_cgal.cpp)
target_link_libraries(roadvib_mesher_cgal PRIVATE roadvib_common CGAL::CGAL)
if(ROADVIB_MESHER_PARALLEL)
  find_package(TBB QUIET)
  if(TBB_FOUND)
    include(CGAL_TBB_support)
    target_link_libraries(roadvib_mesher_cgal PUBLIC CGAL::TBB_support)
  else()
    message(STATUS "roadvib mesher: TBB not found, --parallel falls back to the sequential mesher")
  endif()
endif()
roadvib_warnings(roadvib_mesher_cgal)

file(GLOB ROADVIB_MESHER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM ROADVIB_MESHER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/interior_cgal.cpp)
add_library(roadvib_mesher STATIC ${ROADVIB_MESHER_SOURCES})
target_include_directories(roadvib_mesher PUBLIC include)
target_link_libraries(roadvib_mesher PUBLIC roadvib_common roadvib_element_kernels PRIVATE roadvib_mesher_cgal tomlplusplus::tomlplusplus fmt::fmt)
roadvib_warnings(roadvib_mesher)
