# Element-kernel benchmark: generated kernels against a hand-written Eigen loop (not run by CTest).
roadvib_add_bench(bench_element_kernels SOURCES element_kernels.cpp LIBS roadvib_element_kernels Eigen3::Eigen)
target_include_directories(bench_element_kernels PRIVATE ${PROJECT_SOURCE_DIR}/tests/element_kernels)
