# truck_over_bump: the vehicle step (a thin program over the vehicle stage, stages/vehicle).
roadvib_add_example(truck_over_bump SOURCES truck_over_bump.cpp LIBS roadvib_stage_vehicle)
