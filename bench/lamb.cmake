# Full-size Lamb benchmark: spectral-element box and the mesher's tet4/tet10 hemisphere, implicit and
# explicit; prints DOFs, factor nonzeros, memory, time per step, total and the closed-form error (not run by CTest).
if(TARGET roadvib_sem AND TARGET roadvib_hemisphere)
  roadvib_add_bench(bench_lamb SOURCES lamb_bench.cpp ${PROJECT_SOURCE_DIR}/examples/lamb/lamb_error.cpp
                    LIBS roadvib_sem roadvib_hemisphere roadvib_curved_sem roadvib_lamb_reference roadvib_layered_reference fmt::fmt)
  target_include_directories(bench_lamb PRIVATE ${PROJECT_SOURCE_DIR}/examples/lamb)
endif()
