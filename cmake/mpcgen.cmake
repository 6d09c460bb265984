# mpcgen_add_solver(<target> DESCRIPTION <file.yaml> [OUTPUT_DIR <dir>])
#
# Generates a solver from a problem description at build time and defines a static library
# <target> with its code; link it and `#include "<name>.h"`. The solver is regenerated when
# the description or the generator changes.
#
# The generator is, in this order: the `mpcgen` target of the same build (add_subdirectory of
# this repository), MPCGEN_EXECUTABLE (set by find_package(mpcgen) or -DMPCGEN_EXECUTABLE=...),
# or an `mpcgen` on the PATH / under CMAKE_PREFIX_PATH. Anything else is a configure error that
# says how to get one.
# MPCGEN_PREBUILT_GENERATOR, when set, comes first: the sanitizer build (.ci/sanitize) generates
# with the release build's mpcgen instead of compiling an instrumented generator it does not test.
include_guard(GLOBAL)

set(MPCGEN_CMAKE_DIR "${CMAKE_CURRENT_LIST_DIR}" CACHE INTERNAL "folder of mpcgen.cmake")
# The binding sources (bindings/ of the source tree; the package config points at the installed copy).
if(MPCGEN_BINDINGS_DIR)
  set(_mpcgen_bindings_dir "${MPCGEN_BINDINGS_DIR}")
else()
  set(_mpcgen_bindings_dir "${CMAKE_CURRENT_LIST_DIR}/../bindings")
endif()
set(MPCGEN_BINDINGS_DIR "${_mpcgen_bindings_dir}" CACHE INTERNAL "folder of the binding sources")
include("${CMAKE_CURRENT_LIST_DIR}/mpcgen_python.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/mpcgen_octave.cmake")

if(NOT TARGET mpcgen)
  find_program(MPCGEN_EXECUTABLE mpcgen DOC "the mpcgen generator")
  if(MPCGEN_EXECUTABLE)
    get_filename_component(_mpcgen_bin_dir "${MPCGEN_EXECUTABLE}" DIRECTORY)
    find_program(MPCGEN_SOLVER_NAME_EXECUTABLE mpcgen-solver-name HINTS "${_mpcgen_bin_dir}" NO_DEFAULT_PATH
                 DOC "prints a description's name (installed next to mpcgen)")
  endif()
  if(NOT MPCGEN_EXECUTABLE OR NOT MPCGEN_SOLVER_NAME_EXECUTABLE)
    message(FATAL_ERROR
      "mpcgen.cmake: no installed mpcgen generator found (looked for `mpcgen` and `mpcgen-solver-name` "
      "on the PATH and under CMAKE_PREFIX_PATH). Build and install it once (needs GiNaC and yaml-cpp only):\n"
      "  cmake -S <mpcgen-source> -B mpcgen-build -DMPCGEN_BUILD_TESTS=OFF -DMPCGEN_BUILD_SIMULATOR=OFF "
      "-DMPCGEN_BUILD_BENCHMARKS=OFF\n"
      "  cmake --build mpcgen-build -j2 && cmake --install mpcgen-build --prefix $HOME/.local\n"
      "then use find_package(mpcgen CONFIG REQUIRED) and configure with -DCMAKE_PREFIX_PATH=$HOME/.local, "
      "or pass -DMPCGEN_EXECUTABLE=<prefix>/bin/mpcgen, or add_subdirectory(<mpcgen-source>) instead.")
  endif()
endif()

# The solver name of a description, read by a YAML parser (yaml-cpp in mpcgen-solver-name): it
# names the emitted files, which CMake must know before the generator runs. In a build that
# defines the generator itself, the reader is compiled once at configure time.
function(_mpcgen_solver_name description out_var)
  if(TARGET mpcgen)
    set(reader "${CMAKE_BINARY_DIR}/mpcgen-configure/mpcgen-solver-name")
    if(NOT EXISTS "${reader}")
      try_compile(compiled "${CMAKE_BINARY_DIR}/mpcgen-configure/build"
                  SOURCES "${MPCGEN_CMAKE_DIR}/../generator/solver_name/mpcgen_solver_name.cpp"
                  LINK_LIBRARIES yaml-cpp
                  CXX_STANDARD 17
                  OUTPUT_VARIABLE compile_log
                  COPY_FILE "${reader}")
      if(NOT compiled)
        message(FATAL_ERROR "mpcgen: could not compile the description-name reader:\n${compile_log}")
      endif()
    endif()
  else()
    set(reader "${MPCGEN_SOLVER_NAME_EXECUTABLE}")
  endif()
  execute_process(COMMAND "${reader}" "${description}"
                  OUTPUT_VARIABLE name ERROR_VARIABLE error RESULT_VARIABLE result
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "mpcgen_add_solver: ${error}")
  endif()
  set(${out_var} "${name}" PARENT_SCOPE)
endfunction()

function(mpcgen_add_solver target)
  cmake_parse_arguments(ARG "" "DESCRIPTION;OUTPUT_DIR" "" ${ARGN})
  if(NOT ARG_DESCRIPTION)
    message(FATAL_ERROR "mpcgen_add_solver(${target}): DESCRIPTION <file.yaml> is required")
  endif()
  get_filename_component(description "${ARG_DESCRIPTION}" ABSOLUTE)
  _mpcgen_solver_name("${description}" solver_name)
  # Re-read the name when the description changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${description}")
  if(ARG_OUTPUT_DIR)
    set(out "${ARG_OUTPUT_DIR}")
  else()
    set(out "${CMAKE_CURRENT_BINARY_DIR}/mpcgen/${solver_name}")
  endif()
  if(MPCGEN_PREBUILT_GENERATOR)
    set(generator ${MPCGEN_PREBUILT_GENERATOR})
    set(generator_dependency ${MPCGEN_PREBUILT_GENERATOR})
  elseif(TARGET mpcgen)
    set(generator $<TARGET_FILE:mpcgen>)
    set(generator_dependency mpcgen)
  else()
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
  # Bindings (mpcgen_add_python_module) read the solver's name and folder from the target.
  set_target_properties(${target} PROPERTIES MPCGEN_SOLVER_NAME ${solver_name} MPCGEN_SOLVER_DIR ${out})
endfunction()
