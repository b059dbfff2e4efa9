# Benchmark executables: they print wall time, rates and memory; never run by CTest (roadvib_add_bench).
macro(roadvib_add_bench)
  roadvib_add_program(${ARGN})
endmacro()
roadvib_include_parts()
