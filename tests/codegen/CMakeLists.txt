# Tests of the symbolic generator and of the generated vehicle models.
# Generated equations against hand-derived ones (pendulum, quarter car), symbolic Jacobians against
# finite differences (trucks), static balance of the truck defaults: these name shipped models.
roadvib_add_gtest(test_codegen_models
  SOURCES test_pendulum.cpp test_quarter_car.cpp test_truck_jacobians.cpp
  LIBS roadvib_model_registry
  LABELS codegen)

# The generator itself: printer rules, derivation identities, description errors.
roadvib_add_gtest(test_codegen_generator
  SOURCES test_printer.cpp test_derivation.cpp test_description_errors.cpp
  LIBS roadvib_codegen
  LABELS codegen)

# The checks every discovered model gets (models/ and ROADVIB_USER_MODELS alike), one program registered
# once per model and check: model.NAME.CHECK runs `test_model_checks --model NAME --generator gen_NAME`
# on the GoogleTest suite CHECK (model_checks/: compile flags, regeneration, Lagrange's equations, static
# equilibrium, registry entry). A new description file adds its tests with no edit here.
find_package(nlohmann_json REQUIRED)
file(GLOB model_check_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model_checks/*.cpp)
add_executable(test_model_checks ${model_check_sources})
target_link_libraries(test_model_checks PRIVATE GTest::gtest roadvib_model_registry roadvib_vehicle
                      nlohmann_json::nlohmann_json)
target_compile_definitions(test_model_checks PRIVATE ROADVIB_BINARY_DIR="${PROJECT_BINARY_DIR}")
roadvib_warnings(test_model_checks)
add_dependencies(test_model_checks models)
get_property(model_names GLOBAL PROPERTY ROADVIB_MODELS)
foreach(m ${model_names})
  foreach(check GeneratedCode Regeneration Lagrange StaticEquilibrium Registry)
    add_test(NAME model.${m}.${check}
             COMMAND test_model_checks --gtest_filter=${check}.* --model ${m} --generator $<TARGET_FILE:gen_${m}>)
    set(labels codegen models)
    if(check STREQUAL "StaticEquilibrium")
      list(APPEND labels vehicle)
    endif()
    set_tests_properties(model.${m}.${check} PROPERTIES LABELS "${labels}" TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()
endforeach()

