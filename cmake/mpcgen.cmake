# mpcgen_add_solver(<target> DESCRIPTION <file.yaml> [OUTPUT_DIR <dir>])
#
# Generates a solver from a problem description at build time and defines a static library
# <target> with its code; link it and `#include "<name>.h"`. The solver is regenerated when
# the description or the generator changes.
function(mpcgen_add_solver target)
  cmake_parse_arguments(ARG "" "DESCRIPTION;OUTPUT_DIR" "" ${ARGN})
  if(NOT ARG_DESCRIPTION)
    message(FATAL_ERROR "mpcgen_add_solver(${target}): DESCRIPTION <file.yaml> is required")
  endif()
  get_filename_component(description "${ARG_DESCRIPTION}" ABSOLUTE)
  # The emitted files are named after the description's `name:` key.
  file(STRINGS "${description}" name_line REGEX "^name:[ \t]*[A-Za-z_][A-Za-z0-9_]*" LIMIT_COUNT 1)
  string(REGEX REPLACE "^name:[ \t]*([A-Za-z_][A-Za-z0-9_]*).*" "\\1" solver_name "${name_line}")
  if(NOT solver_name)
    message(FATAL_ERROR "mpcgen_add_solver(${target}): no 'name:' line found in ${description}")
  endif()
  if(ARG_OUTPUT_DIR)
    set(out "${ARG_OUTPUT_DIR}")
  else()
    set(out "${CMAKE_CURRENT_BINARY_DIR}/mpcgen/${solver_name}")
  endif()
  if(TARGET mpcgen)
    set(generator $<TARGET_FILE:mpcgen>)
    set(generator_dependency mpcgen)
  else()
    find_program(MPCGEN_EXECUTABLE mpcgen REQUIRED)
    set(generator ${MPCGEN_EXECUTABLE})
    set(generator_dependency ${MPCGEN_EXECUTABLE})
  endif()
  add_custom_command(
    OUTPUT ${out}/${solver_name}.h ${out}/${solver_name}.cpp ${out}/${solver_name}.json
    COMMAND ${generator} ${description} -o ${out}
    DEPENDS ${description} ${generator_dependency}
    COMMENT "mpcgen: generating ${solver_name} from ${ARG_DESCRIPTION}")
  add_library(${target} STATIC ${out}/${solver_name}.cpp ${out}/${solver_name}.h)
  target_include_directories(${target} PUBLIC ${out})
  target_compile_features(${target} PUBLIC cxx_std_17)
endfunction()
