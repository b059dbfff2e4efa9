# Vehicle model descriptions: each models/NAME.cpp becomes roadvib_model_NAME (see cmake/RoadvibModels.cmake).
add_library(roadvib_vehicle_api INTERFACE)
target_include_directories(roadvib_vehicle_api INTERFACE ${PROJECT_SOURCE_DIR}/runtime/include)
foreach(m pendulum quarter_car truck_2d truck_3axle_2d)
  roadvib_add_model(${m})
  # Generated code must compile warning-free: enforce it for the generated libraries only.
  target_compile_options(roadvib_model_${m} PRIVATE -Werror)
endforeach()
