# The estimates made before the work, against what the runs then take: each program run at a small and a
# medium size (a process of its own, so its peak is its own), the estimate within 30 % of the measured peak
# memory, the time estimate printed, finite and positive (its accuracy is measured, not tested: timings belong
# to bench/).
set(programs lamb ground_response truck_over_bump postprocess mesh_ground)
set(defs "")
set(ok TRUE)
foreach(p ${programs})
  if(TARGET ${p})
    list(APPEND defs "ROADVIB_EXE_${p}=\"$<TARGET_FILE:${p}>\"")
  else()
    set(ok FALSE)
  endif()
endforeach()
if(ok)
  find_package(nlohmann_json REQUIRED)
  roadvib_add_gtest(test_estimates SOURCES test_estimates.cpp LIBS roadvib_common nlohmann_json::nlohmann_json
                    LABELS estimates)
  target_compile_definitions(test_estimates PRIVATE ${defs})
  add_dependencies(test_estimates ${programs})
endif()
