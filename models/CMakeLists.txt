# Vehicle model descriptions: each models/NAME.cpp becomes roadvib_model_NAME (see cmake/RoadvibModels.cmake).
add_library(roadvib_vehicle_api INTERFACE)
target_include_directories(roadvib_vehicle_api INTERFACE ${PROJECT_SOURCE_DIR}/runtime/include)
foreach(m pendulum quarter_car truck_2d truck_3axle_2d truck_3d truck_3axle_3d city_bus_3d car_3d)
  roadvib_add_model(${m})
  # Generated code must compile warning-free: enforce it for the generated libraries only.
  target_compile_options(roadvib_model_${m} PRIVATE -Werror)
endforeach()

# The model registry links every generated model (truck_over_bump --model NAME).
add_library(roadvib_model_registry STATIC ${CMAKE_CURRENT_SOURCE_DIR}/registry.cpp)
target_include_directories(roadvib_model_registry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roadvib_model_registry PUBLIC roadvib_model_pendulum roadvib_model_quarter_car
  roadvib_model_truck_2d roadvib_model_truck_3axle_2d
  roadvib_model_truck_3d roadvib_model_truck_3axle_3d roadvib_model_city_bus_3d roadvib_model_car_3d roadvib_common roadvib_vehicle_api)
roadvib_warnings(roadvib_model_registry)
