# Ground-step examples: lamb, the point-load mode verified on Lamb's problem (spectral-element box
# by default, the mesher's hemisphere as an option), with the closed-form check of tests/reference.
if(TARGET roadvib_sem AND TARGET roadvib_hemisphere)
  roadvib_add_example(lamb SOURCES ${CMAKE_CURRENT_LIST_DIR}/lamb/lamb.cpp ${CMAKE_CURRENT_LIST_DIR}/lamb/lamb_error.cpp
                      LIBS roadvib_sem roadvib_hemisphere roadvib_curved_sem roadvib_common roadvib_lamb_reference roadvib_layered_reference CLI11::CLI11 fmt::fmt)
endif()
