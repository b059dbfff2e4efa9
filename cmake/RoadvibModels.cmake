# Vehicle models: one description file is one model.
#
# roadvib_discover_models(): every NAME.cpp of models/ (unless ROADVIB_SHIPPED_MODELS is OFF) and of each
# folder of ROADVIB_USER_MODELS (a ;-list) is a description. Each becomes, with no other edit:
#   gen_NAME            the description compiled against the GiNaC code generator (codegen/);
#   generate_NAME       the target that runs gen_NAME, writing ${ROADVIB_GENERATED_DIR}/roadvib/models/NAME.hpp/.cpp
#                       (never edited by hand, never committed); `models` runs every generate_NAME;
#   roadvib_model_NAME  the generated code compiled warning-free (-Werror);
#   an entry of the registry's table (roadvib_model_registry: models::make_model("NAME")), whose source
#   ${ROADVIB_GENERATED_DIR}/roadvib/models/registry_table.cpp is written here from the discovered list.
# Any change of a description or of the generator regenerates automatically. The discovered names (sorted)
# are the global property ROADVIB_MODELS: the tests register their per-model checks from it.
set(ROADVIB_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set(ROADVIB_GENERATOR_DIR ${CMAKE_BINARY_DIR}/models)
file(MAKE_DIRECTORY ${ROADVIB_GENERATED_DIR}/roadvib/models)
if(NOT TARGET models)
  add_custom_target(models)
endif()

# C++ keywords (and the names the build itself takes) cannot be model names: the name is a class name,
# part of target names (roadvib_model_registry is the registry, gen_element_kernels and
# generate_element_kernels the element kernels' generator) and of generated file names (registry_table.cpp).
set(ROADVIB_RESERVED_MODEL_NAMES
  alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t char16_t char32_t class
  compl concept const consteval constexpr constinit const_cast continue co_await co_return co_yield decltype
  default delete do double dynamic_cast else enum explicit export extern false float for friend goto if inline
  int long mutable namespace new noexcept not not_eq nullptr operator or or_eq private protected public
  register reinterpret_cast requires return short signed sizeof static static_assert static_cast struct
  switch template this thread_local throw true try typedef typeid typename union unsigned using virtual void
  volatile wchar_t while xor xor_eq registry registry_table element_kernels)

# roadvib_add_model(NAME FILE): the targets of one description (see the top of this file).
function(roadvib_add_model name desc)
  add_executable(gen_${name} ${desc})
  target_link_libraries(gen_${name} PRIVATE roadvib_codegen)
  set_target_properties(gen_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${ROADVIB_GENERATOR_DIR})
  roadvib_warnings(gen_${name})
  set(out_hpp ${ROADVIB_GENERATED_DIR}/roadvib/models/${name}.hpp)
  set(out_cpp ${ROADVIB_GENERATED_DIR}/roadvib/models/${name}.cpp)
  # --description-file: error messages name the real path, and the Model's name must be NAME.
  add_custom_command(
    OUTPUT ${out_hpp} ${out_cpp}
    COMMAND gen_${name} --out-dir ${ROADVIB_GENERATED_DIR}/roadvib/models --description-file ${desc}
    DEPENDS gen_${name}
    COMMENT "Generating vehicle model ${name} (GiNaC) from ${desc}"
    VERBATIM)
  add_custom_target(generate_${name} DEPENDS ${out_hpp} ${out_cpp})
  add_dependencies(models generate_${name})
  add_library(roadvib_model_${name} STATIC ${out_cpp})
  add_dependencies(roadvib_model_${name} generate_${name})
  target_include_directories(roadvib_model_${name} PUBLIC ${ROADVIB_GENERATED_DIR})
  target_link_libraries(roadvib_model_${name} PUBLIC roadvib_vehicle_api)
  roadvib_warnings(roadvib_model_${name})
  # Generated code must compile warning-free, for the shipped and the user models alike.
  target_compile_options(roadvib_model_${name} PRIVATE -Werror)
endfunction()

# The description files of one folder, checked: NAME must be a C++ identifier and not reserved.
function(roadvib_model_files dir out)
  file(GLOB files CONFIGURE_DEPENDS ${dir}/*.cpp)
  foreach(f ${files})
    get_filename_component(name ${f} NAME_WE)
    if(NOT name MATCHES "^[A-Za-z][A-Za-z0-9_]*$")
      message(FATAL_ERROR "vehicle model description ${f}: the file name '${name}' is the model's name and must be "
                          "a C++ identifier (a letter, then letters, digits or '_'); rename the file")
    endif()
    if(name IN_LIST ROADVIB_RESERVED_MODEL_NAMES)
      message(FATAL_ERROR "vehicle model description ${f}: the model name '${name}' is a C++ keyword or a name the "
                          "build uses itself; rename the file")
    endif()
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# Discovers the descriptions, adds their targets and writes the registry's table (see the top of this file).
function(roadvib_discover_models)
  set(files)
  if(ROADVIB_SHIPPED_MODELS)
    roadvib_model_files(${PROJECT_SOURCE_DIR}/models shipped)
    list(APPEND files ${shipped})
  endif()
  set(user_dirs)
  foreach(dir ${ROADVIB_USER_MODELS})
    get_filename_component(abs ${dir} ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR})
    if(NOT IS_DIRECTORY ${abs})
      message(FATAL_ERROR "ROADVIB_USER_MODELS: '${dir}' is not a folder (relative folders are taken from ${PROJECT_SOURCE_DIR})")
    endif()
    list(APPEND user_dirs ${abs})
  endforeach()
  list(REMOVE_DUPLICATES user_dirs)
  foreach(abs ${user_dirs})
    roadvib_model_files(${abs} user)
    if(NOT user)
      message(WARNING "ROADVIB_USER_MODELS: the folder ${abs} holds no description NAME.cpp")
    endif()
    list(APPEND files ${user})
  endforeach()

  # One file per name: the name is the class, the targets and the registry's key.
  set(names)
  foreach(f ${files})
    get_filename_component(name ${f} NAME_WE)
    if(DEFINED _roadvib_model_file_${name} AND _roadvib_model_file_${name} STREQUAL f)
      continue()  # models/ given again as a user folder
    elseif(DEFINED _roadvib_model_file_${name})
      message(FATAL_ERROR "two vehicle model descriptions are named '${name}': ${_roadvib_model_file_${name}} and "
                          "${f}; rename one of them (the file name is the model's name)")
    endif()
    set(_roadvib_model_file_${name} ${f})
    list(APPEND names ${name})
  endforeach()
  if(NOT names)
    message(FATAL_ERROR "no vehicle model description NAME.cpp found (ROADVIB_SHIPPED_MODELS=${ROADVIB_SHIPPED_MODELS}, "
                        "ROADVIB_USER_MODELS='${ROADVIB_USER_MODELS}')")
  endif()
  list(SORT names)  # deterministic order: the registry, the help texts and the tests list models by name

  set(includes "")
  set(entries "")
  foreach(name ${names})
    roadvib_add_model(${name} ${_roadvib_model_file_${name}})
    string(APPEND includes "#include \"roadvib/models/${name}.hpp\"\n")
    string(APPEND entries "    {${name}::kName, ${name}::kDescription, &make_${name}},\n")
  endforeach()
  set_property(GLOBAL PROPERTY ROADVIB_MODELS ${names})
  list(JOIN names ", " listed)
  message(STATUS "vehicle models: ${listed}")

  # The registry's table; file(CONFIGURE) rewrites it only when the list changed.
  set(table ${ROADVIB_GENERATED_DIR}/roadvib/models/registry_table.cpp)
  file(CONFIGURE OUTPUT ${table} @ONLY CONTENT
"// Generated by CMake (cmake/RoadvibModels.cmake) from the discovered vehicle descriptions: do not edit.
// The registry's table: every model of this build, sorted by name.
#include \"registry_table.hpp\"

@includes@
namespace roadvib::models {

namespace {
const ModelEntry kTable[] = {
@entries@};
}  // namespace

std::span<const ModelEntry> model_table() { return kTable; }

}  // namespace roadvib::models
")
  set(ROADVIB_MODEL_NAMES ${names} PARENT_SCOPE)
  set(ROADVIB_MODEL_REGISTRY_TABLE ${table} PARENT_SCOPE)
endfunction()
