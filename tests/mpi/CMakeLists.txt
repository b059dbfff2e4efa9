# The ground step split over MPI ranks (slabs along x with ghost planes) against the whole box on one process:
# run under mpirun with 2 and 3 ranks (oversubscribed: CI has 2 cores; root allowed, as CI runs as root).
if(NOT ROADVIB_HAS_MPI)
  message(STATUS "tests/mpi: not built (no MPI)")
  return()
endif()
add_executable(test_mpi_slabs test_mpi_slabs.cpp)
find_package(EXPAT REQUIRED)  # the snapshots read back by tests/common_vtk's reader
target_link_libraries(test_mpi_slabs PRIVATE GTest::gtest roadvib_mpi EXPAT::EXPAT)
roadvib_warnings(test_mpi_slabs)
foreach(np 2 3)
  add_test(NAME MpiSlabs.ranks${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe $<TARGET_FILE:test_mpi_slabs>)
  set_tests_properties(MpiSlabs.ranks${np} PROPERTIES TIMEOUT 600 LABELS mpi PROCESSORS 2
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endforeach()
# ground_response under mpirun against one process (byte for byte), interrupted and resumed, and a bad option.
add_test(NAME MpiGroundResponse.TwoRanksEqualOneProcess
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ground_response_ranks.sh $<TARGET_FILE_DIR:ground_response>
                 ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/ground_response_ranks)
set_tests_properties(MpiGroundResponse.TwoRanksEqualOneProcess PROPERTIES TIMEOUT 600 LABELS mpi PROCESSORS 2
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;ROADVIB_GREEN_CACHE=${PROJECT_BINARY_DIR}/test-green-cache")
# The whole-run case (validation) under mpirun against one process; refusals of what runs on one process only.
add_test(NAME MpiValidation.TwoRanksEqualOneProcess
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validation_ranks.sh $<TARGET_FILE_DIR:validation>
                 ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/validation_ranks)
set_tests_properties(MpiValidation.TwoRanksEqualOneProcess PROPERTIES TIMEOUT 600 LABELS mpi PROCESSORS 2
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;ROADVIB_GREEN_CACHE=${PROJECT_BINARY_DIR}/test-green-cache")
