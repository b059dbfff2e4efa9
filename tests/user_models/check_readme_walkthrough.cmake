# cmake -P script of the test user_models.readme_walkthrough_is_current: the README's walk-through shows the
# description file examples/user_models/delivery_van.cpp verbatim (the file the user-model test builds and
# runs), so the walk-through a user copies is the one that is tested. Input (-D): SOURCE_DIR.
cmake_minimum_required(VERSION 3.25)
file(READ ${SOURCE_DIR}/README.md readme)
file(READ ${SOURCE_DIR}/examples/user_models/delivery_van.cpp van)
string(FIND "${readme}" "```cpp\n${van}```" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md does not show examples/user_models/delivery_van.cpp verbatim in a ```cpp block: "
                      "copy the file into the walk-through")
endif()
string(REGEX MATCHALL "\n" lines "${van}")
list(LENGTH lines n)
if(n GREATER 80)
  message(FATAL_ERROR "the walk-through's description has ${n} lines: keep it under 80")
endif()
message(STATUS "README walk-through: the description (${n} lines) is current")
