# GoogleTest suites, one folder per area (tests/<area>/CMakeLists.txt), run through CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# roadvib_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l])
function(roadvib_add_gtest name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${A_LIBS})
  target_compile_definitions(${name} PRIVATE
    ROADVIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROADVIB_BINARY_DIR="${PROJECT_BINARY_DIR}"
    ROADVIB_SHARED_DIR="${ROADVIB_SHARED_DIR}")
  roadvib_warnings(${name})
  # One OpenMP thread per test: CTest runs tests side by side on the 2 cores, and oversubscribed OpenMP
  # barriers are many times slower than one thread.
  # The Green's functions' cache of the programs the tests run: in the build tree, not the user's home.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS "${A_LABELS}"
                       ENVIRONMENT "OMP_NUM_THREADS=1;ROADVIB_GREEN_CACHE=${PROJECT_BINARY_DIR}/test-green-cache")
endfunction()

# A python3 with VTK's own readers and filters (Debian's python3-vtk9, installed by scripts/setup.sh): the
# tests that read the project's VTU/PVD files back with VTK are registered only where it exists.
set(ROADVIB_VTK_PYTHON "")
find_program(ROADVIB_PATH_PYTHON3 python3)
foreach(py ${ROADVIB_PATH_PYTHON3} /usr/bin/python3)
  if(NOT ROADVIB_VTK_PYTHON AND EXISTS "${py}")
    execute_process(COMMAND ${py} -c "import vtkmodules.vtkIOXML, vtkmodules.vtkFiltersVerdict, vtkmodules.vtkFiltersCore"
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(ROADVIB_VTK_PYTHON "${py}")
    endif()
  endif()
endforeach()
message(STATUS "tests: python3 with VTK: '${ROADVIB_VTK_PYTHON}'")

file(GLOB areas CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${areas})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
