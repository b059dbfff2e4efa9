# End to end: validation and sensitivity run the whole-run case through roadvib_pipeline (stages/).
if(TARGET roadvib_pipeline)
  foreach(prog validation sensitivity)
    roadvib_add_example(${prog} SOURCES ${CMAKE_CURRENT_LIST_DIR}/${prog}.cpp LIBS roadvib_pipeline)
    add_dependencies(${prog} truck_over_bump ground_response postprocess)
  endforeach()
endif()
