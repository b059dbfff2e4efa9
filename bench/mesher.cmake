# bench_mesh_ground: time and peak memory to mesh the paper's default ground model.
if(TARGET roadvib_mesher)
  roadvib_add_bench(bench_mesh_ground SOURCES ${CMAKE_CURRENT_LIST_DIR}/mesh_ground_bench.cpp
                    LIBS roadvib_mesher roadvib_common CLI11::CLI11)
endif()
