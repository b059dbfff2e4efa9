# End to end: small validation and sensitivity runs through the three stage executables; each stage
# re-run alone from the previous stage's files, and a run from its resolved whole-run case, reproduce the
# results exactly; case-file errors name file, line and item.
if(TARGET validation AND TARGET sensitivity)
  find_package(nlohmann_json REQUIRED)
  foreach(t test_pipeline test_case_file test_case_rerun test_sensitivity)
    roadvib_add_gtest(${t} SOURCES ${t}.cpp LIBS roadvib_common nlohmann_json::nlohmann_json LABELS pipeline)
    target_compile_definitions(${t} PRIVATE VALIDATION_EXE="$<TARGET_FILE:validation>"
                               SENSITIVITY_EXE="$<TARGET_FILE:sensitivity>" GROUND_RESPONSE_EXE="$<TARGET_FILE:ground_response>"
                               POSTPROCESS_EXE="$<TARGET_FILE:postprocess>")
    add_dependencies(${t} validation sensitivity)
  endforeach()
endif()
