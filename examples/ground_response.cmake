# ground_response: the ground step of the paper's model (a thin program over the ground stage, stages/ground).
if(TARGET roadvib_stage_ground)
  roadvib_add_example(ground_response SOURCES ${CMAKE_CURRENT_LIST_DIR}/ground_response.cpp LIBS roadvib_stage_ground)
endif()
