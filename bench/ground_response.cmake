# Ground-step benchmark: the paper's ground model at 50 Hz under the truck's loads (the stages called in process).
if(TARGET roadvib_pipeline)
  roadvib_add_bench(bench_ground_response SOURCES ground_response_bench.cpp ground_scaling.cpp
                    LIBS roadvib_pipeline CLI11::CLI11)
  if(TARGET roadvib_mesher)  # --hemisphere meshes the hexahedral hemisphere
    target_link_libraries(bench_ground_response PRIVATE roadvib_mesher)
    target_compile_definitions(bench_ground_response PRIVATE ROADVIB_BENCH_HEMISPHERE)
  endif()
  if(ROADVIB_HAS_MPI)  # --scaling starts ground_response under mpirun
    target_compile_definitions(bench_ground_response PRIVATE ROADVIB_MPIEXEC="${MPIEXEC_EXECUTABLE}"
                               ROADVIB_EXAMPLES_DIR="$<TARGET_FILE_DIR:ground_response>")
    add_dependencies(bench_ground_response ground_response)
  endif()
endif()
# The road-less moving-load case against the layered reference (errors, time, memory).
if(TARGET roadvib_pipeline)
  roadvib_add_bench(bench_moving_load SOURCES moving_load_bench.cpp
                    LIBS roadvib_pipeline roadvib_post roadvib_layered_reference roadvib_lamb_reference CLI11::CLI11)
endif()
# The ground stage's Green's-function route against its moving-load run (the same case), and its cost.
if(TARGET roadvib_pipeline)
  roadvib_add_bench(bench_green SOURCES green_bench.cpp LIBS roadvib_pipeline roadvib_post CLI11::CLI11)
endif()
