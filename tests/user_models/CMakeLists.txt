# One description file in a user folder is one model, with no other edit: check_user_model.cmake configures
# and builds a scratch copy of the project with -DROADVIB_USER_MODELS (only truck_over_bump, only the user
# model) and runs it; it also checks the configure errors for a duplicate and for a bad model name, and that
# the source tree is left untouched. Slow (a configure and a partial build): labels slow and configure.
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set(launcher "")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(JOIN CMAKE_CXX_COMPILER_LAUNCHER "|" launcher)  # a launcher with arguments is a ;-list
endif()
add_test(NAME user_models.one_file_is_one_model
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSCRATCH=${scratch}
                 -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DLAUNCHER=${launcher}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_user_model.cmake)
set_tests_properties(user_models.one_file_is_one_model PROPERTIES LABELS "slow;configure;models" TIMEOUT 1800)

# The README's walk-through shows that same description file verbatim (and under 80 lines).
add_test(NAME user_models.readme_walkthrough_is_current
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_walkthrough.cmake)
set_tests_properties(user_models.readme_walkthrough_is_current PROPERTIES LABELS "models")
