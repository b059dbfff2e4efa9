# Independent closed-form references for the ground step checks: Lamb's problem, surface point
# load on a homogeneous half-space (Kausel 2013 closed forms, Pekeris 1955, a numerical Cagniard-de Hoop
# evaluation), convolved with the Ricker source of the `lamb` executable. Used by the FEM tests, by `lamb`
# (to print its error) and by the benchmark, so it is built whether or not the tests are.
set(_ref ${CMAKE_CURRENT_LIST_DIR})
add_library(roadvib_lamb_reference STATIC
  ${_ref}/elliptic.cpp ${_ref}/quadrature.cpp ${_ref}/rayleigh_roots.cpp ${_ref}/lamb_kausel.cpp
  ${_ref}/lamb_pekeris.cpp ${_ref}/lamb_cagniard.cpp ${_ref}/lamb_ricker.cpp ${_ref}/trace_error.cpp)
target_include_directories(roadvib_lamb_reference PUBLIC ${_ref}/include PRIVATE ${_ref})
target_link_libraries(roadvib_lamb_reference PUBLIC roadvib_common)
roadvib_warnings(roadvib_lamb_reference)

# Layered, damped soil (N layers over a half-space): exact layer stiffness matrices (Kausel and Roesset
# 1981), discrete wavenumber integration (Bouchon 1981) at complex frequency (Phinney 1965); Ricker point
# responses for `lamb --layers` and moving point loads by superposition.
add_library(roadvib_layered_reference STATIC
  ${_ref}/layered_stiffness.cpp ${_ref}/layered_green.cpp ${_ref}/layered_moving.cpp)
target_include_directories(roadvib_layered_reference PUBLIC ${_ref}/include PRIVATE ${_ref})
target_link_libraries(roadvib_layered_reference PUBLIC roadvib_common PRIVATE Eigen3::Eigen)
roadvib_warnings(roadvib_layered_reference)
