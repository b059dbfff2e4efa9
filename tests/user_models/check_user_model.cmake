# cmake -P script of the test user_models.one_file_is_one_model (see CMakeLists.txt here). Inputs (-D):
# SOURCE_DIR, SCRATCH (emptied first), GENERATOR, MAKE_PROGRAM, CXX_COMPILER, LAUNCHER ('|'-separated,
# may be empty), BUILD_TYPE.
#  1. the README walk-through's description examples/user_models/delivery_van.cpp copied into SCRATCH/my_models;
#  2. a scratch build configured with -DROADVIB_USER_MODELS=SCRATCH/my_models -DROADVIB_SHIPPED_MODELS=OFF,
#     only truck_over_bump built: its libraries must not include the ground, SEM, FEM, mesher or
#     post-processing ones;
#  3. truck_over_bump --model delivery_van runs (over a pothole under its left wheels) and writes its
#     per-wheel contact forces; --list-models and --help
#     list the user model (and only it); a shipped model is unknown there;
#  4. configure errors: the same name in models/ and in a user folder (both files named), a file name that
#     is not a C++ identifier;
#  5. the source tree is the same before and after (git status, and every file of models/ by content).
cmake_minimum_required(VERSION 3.25)

function(fail what)
  message(FATAL_ERROR "user model check: ${what}")
endfunction()

# Runs a command; its output goes to SCRATCH/NAME.log and into OUT; fails on a non-zero exit unless ALLOW_FAIL.
function(run name out)
  cmake_parse_arguments(A "ALLOW_FAIL" "" "COMMAND" ${ARGN})
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${A_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE o)
  string(TIMESTAMP t1 "%s")
  math(EXPR dt "${t1} - ${t0}")
  file(WRITE ${SCRATCH}/${name}.log "${o}")
  message(STATUS "${name}: exit ${rc}, ${dt} s")
  if(NOT A_ALLOW_FAIL AND NOT rc EQUAL 0)
    string(LENGTH "${o}" n)
    if(n GREATER 6000)
      math(EXPR from "${n} - 6000")
      string(SUBSTRING "${o}" ${from} -1 o)
    endif()
    fail("${name} failed (exit ${rc}):\n${o}")
  endif()
  set(${out} "${o}" PARENT_SCOPE)
  set(${out}_rc ${rc} PARENT_SCOPE)
endfunction()

# What "touched" means: git's view of the worktree (if it is one) and the content of every file of models/.
function(snapshot out)
  set(s "")
  find_program(GIT git)
  if(GIT AND EXISTS ${SOURCE_DIR}/.git)
    execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} status --porcelain --untracked-files=all
                    OUTPUT_VARIABLE g RESULT_VARIABLE rc)
    string(APPEND s "git status (${rc}):\n${g}")
  endif()
  file(GLOB_RECURSE files LIST_DIRECTORIES true ${SOURCE_DIR}/models/*)
  list(SORT files)
  foreach(f ${files})
    if(IS_DIRECTORY ${f})
      string(APPEND s "${f}/\n")
    else()
      file(SHA256 ${f} h)
      string(APPEND s "${f} ${h}\n")
    endif()
  endforeach()
  set(${out} "${s}" PARENT_SCOPE)
endfunction()

function(expect_in haystack needle what)
  string(FIND "${haystack}" "${needle}" i)
  if(i EQUAL -1)
    fail("${what}: expected '${needle}' in:\n${haystack}")
  endif()
endfunction()

function(expect_not_in haystack needle what)
  string(FIND "${haystack}" "${needle}" i)
  if(NOT i EQUAL -1)
    fail("${what}: unexpected '${needle}' in:\n${haystack}")
  endif()
endfunction()

foreach(v SOURCE_DIR SCRATCH GENERATOR CXX_COMPILER)
  if(NOT ${v})
    fail("-D${v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH}/my_models)
snapshot(before)

# 1. The user's description: the README walk-through's van, as the user would save it.
file(COPY ${SOURCE_DIR}/examples/user_models/delivery_van.cpp DESTINATION ${SCRATCH}/my_models)
# The configure-error checks below use the quarter car (a shipped name) and a renamed copy of it.
file(READ ${SOURCE_DIR}/models/quarter_car.cpp desc)
string(REPLACE "Model m(\"quarter_car\"" "Model m(\"my_quarter_car\"" renamed "${desc}")
if(renamed STREQUAL desc)
  fail("models/quarter_car.cpp no longer constructs Model m(\"quarter_car\", ...): update this test")
endif()

set(common -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DROADVIB_BUILD_TESTS=OFF -DROADVIB_BUILD_MESHER=OFF)
if(MAKE_PROGRAM)
  list(APPEND common -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
if(BUILD_TYPE)
  list(APPEND common -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
endif()
if(LAUNCHER)
  string(REPLACE "|" ";" launcher "${LAUNCHER}")
  list(APPEND common "-DCMAKE_CXX_COMPILER_LAUNCHER=${launcher}")
endif()

# 2. Configure and build truck_over_bump with the user model only.
set(build ${SCRATCH}/build)
run(configure conf COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} ${common}
    -DROADVIB_SHIPPED_MODELS=OFF -DROADVIB_USER_MODELS=${SCRATCH}/my_models)
expect_in("${conf}" "vehicle models: delivery_van\n" "configure")
run(build out COMMAND ${CMAKE_COMMAND} --build ${build} --target truck_over_bump --parallel 2)
file(GLOB_RECURSE libs RELATIVE ${build} ${build}/*.a)
list(SORT libs)
message(STATUS "libraries built for truck_over_bump: ${libs}")
foreach(lib ${libs})
  foreach(heavy roadvib_sem roadvib_fem roadvib_hemisphere roadvib_mesher roadvib_post roadvib_stage_ground
                roadvib_stage_post roadvib_pipeline roadvib_element_kernels)
    if(lib MATCHES "/lib${heavy}\\.a$")
      fail("truck_over_bump pulled in ${lib}: the vehicle step needs no ground, mesher or post-processing library")
    endif()
  endforeach()
endforeach()
expect_in("${libs}" "models/libroadvib_model_delivery_van.a" "libraries")
if(GENERATOR STREQUAL "Ninja")
  run(ninja_query q COMMAND ${MAKE_PROGRAM} -C ${build} -t query examples/truck_over_bump)
  foreach(heavy sem fem hemisphere mesher post CGAL)
    if(q MATCHES "libroadvib_${heavy}|${heavy}\\.so")
      fail("truck_over_bump's inputs (ninja -t query) name ${heavy}:\n${q}")
    endif()
  endforeach()
endif()

# 3. Run it.
set(exe ${build}/examples/truck_over_bump)
run(run_user_model out COMMAND ${exe} --model delivery_van --obstacle pothole --obstacle-y-from-m 0 --no-progress
    --out ${SCRATCH}/run)
if(NOT EXISTS ${SCRATCH}/run/contact_forces.csv)
  fail("truck_over_bump --model delivery_van wrote no contact_forces.csv:\n${out}")
endif()
file(STRINGS ${SCRATCH}/run/contact_forces.csv head LIMIT_COUNT 1)
expect_in("${head}" "F_axle2_N" "contact_forces.csv header")
expect_in("${head}" "y_wheel4_m,F_static_wheel4_N,F_dynamic_wheel4_N,F_wheel4_N" "contact_forces.csv header")
expect_in("${out}" "wheel 1 (axle 1, y = +0.850 m)" "the van's wheels")
run(list_models listed COMMAND ${exe} --list-models)
string(REGEX MATCHALL "[^\n]+" lines "${listed}")
list(LENGTH lines n)
if(NOT n EQUAL 1)
  fail("--list-models: expected one line (the user model only):\n${listed}")
endif()
expect_in("${listed}" "delivery_van  Delivery van, 3D" "--list-models")
expect_in("${listed}" "imposed: x_m, phi_spin_rad | tyres: 4 at front_left_centre, front_right_centre" "--list-models")
run(help helped COMMAND ${exe} --help)
expect_in("${helped}" "vehicle model (delivery_van;" "--help")
run(unknown_model out ALLOW_FAIL COMMAND ${exe} --model quarter_car --no-progress --out ${SCRATCH}/run2)
if(out_rc EQUAL 0 OR EXISTS ${SCRATCH}/run2)
  fail("--model quarter_car must fail in a build without the shipped models:\n${out}")
endif()
expect_in("${out}" "unknown model 'quarter_car' (known: delivery_van;" "unknown model")

# 4. Configure errors (they stop the configure in models/, before anything is built).
file(MAKE_DIRECTORY ${SCRATCH}/dup_models ${SCRATCH}/bad_models)
file(WRITE ${SCRATCH}/dup_models/quarter_car.cpp "${desc}")
run(configure_duplicate out ALLOW_FAIL COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${SCRATCH}/build_dup ${common}
    -DROADVIB_USER_MODELS=${SCRATCH}/dup_models)
if(out_rc EQUAL 0)
  fail("a second quarter_car.cpp must stop the configure")
endif()
string(REGEX REPLACE "[ \t\r\n]+" " " flat "${out}")  # CMake wraps long messages
expect_in("${flat}" "two vehicle model descriptions are named 'quarter_car'" "duplicate")
expect_in("${flat}" "${SOURCE_DIR}/models/quarter_car.cpp" "duplicate names the shipped file")
expect_in("${flat}" "${SCRATCH}/dup_models/quarter_car.cpp" "duplicate names the user file")
file(WRITE ${SCRATCH}/bad_models/my-car.cpp "${renamed}")
run(configure_bad_name out ALLOW_FAIL COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${SCRATCH}/build_bad ${common}
    -DROADVIB_SHIPPED_MODELS=OFF -DROADVIB_USER_MODELS=${SCRATCH}/bad_models)
if(out_rc EQUAL 0)
  fail("a description named my-car.cpp must stop the configure")
endif()
string(REGEX REPLACE "[ \t\r\n]+" " " flat "${out}")
expect_in("${flat}" "${SCRATCH}/bad_models/my-car.cpp" "bad name names the file")
expect_in("${flat}" "must be a C++ identifier" "bad name")

# 5. The source tree is untouched.
snapshot(after)
if(NOT before STREQUAL after)
  fail("the source tree changed:\nbefore:\n${before}\nafter:\n${after}")
endif()
file(REMOVE_RECURSE ${SCRATCH})
message(STATUS "user model check: passed")
