# Ground step of the paper's model: moving tyre loads on the layered road and soil (runtime/sem).
if(TARGET roadvib_sem)
  find_package(nlohmann_json REQUIRED)
  roadvib_add_example(ground_response SOURCES ${CMAKE_CURRENT_LIST_DIR}/ground_response/ground_response.cpp
                      LIBS roadvib_sem roadvib_common CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
endif()
