# Example executables users run; each area lists its own in examples/<area>.cmake (roadvib_add_example).
macro(roadvib_add_example)
  roadvib_add_program(${ARGN})
endmacro()
roadvib_include_parts()
