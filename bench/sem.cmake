# Spectral-element brick kernel: time of one stiffness product per element and per DOF (not run by CTest).
roadvib_add_bench(bench_sem_kernel SOURCES sem_kernel.cpp LIBS roadvib_sem fmt::fmt)
