# End to end: validation, sensitivity and setback_sweep run the whole-run case through roadvib_pipeline (stages/);
# case_reference prints the case-file reference generated from the stages' schemas.
if(TARGET roadvib_pipeline)
  foreach(prog validation sensitivity setback_sweep case_reference)
    roadvib_add_example(${prog} SOURCES ${CMAKE_CURRENT_LIST_DIR}/${prog}.cpp LIBS roadvib_pipeline)
  endforeach()
  add_custom_target(case_reference_doc
    COMMAND case_reference ${PROJECT_SOURCE_DIR}/docs/case-reference.md
    DEPENDS case_reference COMMENT "Writing docs/case-reference.md from the stages' schemas" VERBATIM)
endif()
