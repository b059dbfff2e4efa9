# End to end: small validation and sensitivity runs (the three stages in one process); each stage program
# re-run alone from the previous stage's files, and a run from its resolved whole-run case, reproduce the
# results exactly; case-file errors name file, line and item; relative paths in case files are relative to the
# case file; the whole run on the hexahedral hemisphere.
if(TARGET validation AND TARGET sensitivity)
  find_package(nlohmann_json REQUIRED)
  foreach(t test_pipeline test_case_file test_case_rerun test_sensitivity test_case_reference test_case_paths
            test_hemisphere_route)
    roadvib_add_gtest(${t} SOURCES ${t}.cpp LIBS roadvib_common nlohmann_json::nlohmann_json LABELS pipeline)
    target_compile_definitions(${t} PRIVATE VALIDATION_EXE="$<TARGET_FILE:validation>"
                               SENSITIVITY_EXE="$<TARGET_FILE:sensitivity>" GROUND_RESPONSE_EXE="$<TARGET_FILE:ground_response>"
                               POSTPROCESS_EXE="$<TARGET_FILE:postprocess>" CASE_REFERENCE_EXE="$<TARGET_FILE:case_reference>"
                               TRUCK_OVER_BUMP_EXE="$<TARGET_FILE:truck_over_bump>")
    add_dependencies(${t} validation sensitivity ground_response postprocess case_reference truck_over_bump)
  endforeach()
  # The case-file reference lists the build's vehicle models: docs/ holds the one of the shipped models only.
  if(ROADVIB_USER_MODELS)
    target_compile_definitions(test_case_reference PRIVATE ROADVIB_WITH_USER_MODELS)
  endif()
endif()
# setback_sweep: a two-speed sweep of one vehicle on a very coarse ground (setback table, Green's functions
# reused by the second speed) and its refusals of bad --speeds-kmh and --vehicles values.
if(TARGET setback_sweep)
  find_package(nlohmann_json REQUIRED)
  roadvib_add_gtest(test_setback_sweep SOURCES test_setback_sweep.cpp LIBS roadvib_common nlohmann_json::nlohmann_json
                    LABELS pipeline)
  target_compile_definitions(test_setback_sweep PRIVATE SETBACK_SWEEP_EXE="$<TARGET_FILE:setback_sweep>")
  add_dependencies(test_setback_sweep setback_sweep)
endif()
