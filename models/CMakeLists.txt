# Vehicle model descriptions: each models/NAME.cpp (and each NAME.cpp of the ROADVIB_USER_MODELS folders)
# becomes gen_NAME, generate_NAME and roadvib_model_NAME, and an entry of the registry (see
# cmake/RoadvibModels.cmake). Adding a model is adding its file: there is no list to edit.
# The options ROADVIB_SHIPPED_MODELS and ROADVIB_USER_MODELS are set in the top-level CMakeLists.txt.
add_library(roadvib_vehicle_api INTERFACE)
target_include_directories(roadvib_vehicle_api INTERFACE ${PROJECT_SOURCE_DIR}/runtime/include)

roadvib_discover_models()

# The model registry links every generated model (truck_over_bump --model NAME); its table is generated.
add_library(roadvib_model_registry STATIC ${CMAKE_CURRENT_SOURCE_DIR}/registry/registry.cpp ${ROADVIB_MODEL_REGISTRY_TABLE})
target_include_directories(roadvib_model_registry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/registry)
foreach(m ${ROADVIB_MODEL_NAMES})
  target_link_libraries(roadvib_model_registry PUBLIC roadvib_model_${m})
endforeach()
target_link_libraries(roadvib_model_registry PUBLIC roadvib_common roadvib_vehicle_api)
roadvib_warnings(roadvib_model_registry)
