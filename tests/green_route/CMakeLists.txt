# The ground stage's Green's-function route against its moving-load run on small models (8 Hz): the same
# receivers within 2 % L2 and 1 % PPV in the resolved band, moving and standing loads, with and without the
# road; the pulse's band; the symmetry G(x) = G(-x); the grid along x; the cache and its refusals.
if(TARGET roadvib_stage_ground)
  file(GLOB green_route_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  roadvib_add_gtest(test_green_route SOURCES ${green_route_sources} LIBS roadvib_stage_ground roadvib_green roadvib_post
                    LABELS green)
endif()
