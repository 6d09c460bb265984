# One static library `mpcgen_solver_<name>` per checked-in solver under generated/<name>/.
# These are the thesis variants, emitted by mpcgen and compared with a fresh generation by
# the golden test; the harness, tests and benchmarks link them (a generator-only build, with the
# simulator off, defines none of them).
set(MPCGEN_GENERATED_DIR ${PROJECT_SOURCE_DIR}/generated)
file(GLOB MPCGEN_GENERATED_SOLVERS LIST_DIRECTORIES true CONFIGURE_DEPENDS RELATIVE ${MPCGEN_GENERATED_DIR} ${MPCGEN_GENERATED_DIR}/*)
list(SORT MPCGEN_GENERATED_SOLVERS)
set(MPCGEN_SOLVER_NAMES "")
set(MPCGEN_STAGEWISE_SOLVER_NAMES "")
foreach(name IN LISTS MPCGEN_GENERATED_SOLVERS)
  if(MPCGEN_BUILD_SIMULATOR AND IS_DIRECTORY ${MPCGEN_GENERATED_DIR}/${name} AND EXISTS ${MPCGEN_GENERATED_DIR}/${name}/${name}.cpp)
    add_library(mpcgen_solver_${name} STATIC ${MPCGEN_GENERATED_DIR}/${name}/${name}.cpp)
    target_include_directories(mpcgen_solver_${name} PUBLIC ${MPCGEN_GENERATED_DIR}/${name})
    # The emitted code's contract: warning-free, no exceptions, no RTTI.
    target_compile_options(mpcgen_solver_${name} PRIVATE -Wall -Wextra -Werror -Wshadow -fno-exceptions -fno-rtti)
    # The stack footprint (mpcbench --footprint, FootprintTest) reads the .su file GCC writes
    # next to the object; instrumented builds have none (their frames are not the real ones).
    if(NOT MPCGEN_SANITIZE AND NOT MPCGEN_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(mpcgen_solver_${name} PRIVATE -fstack-usage)
    endif()
    # Compiled on its own, as users compile it (and its .su file named after it), not in a unity batch.
    set_target_properties(mpcgen_solver_${name} PROPERTIES MPCGEN_SOLVER_NAME ${name}
                          MPCGEN_SOLVER_DIR ${MPCGEN_GENERATED_DIR}/${name} UNITY_BUILD OFF)
    # The stage-wise solvers (solver.method: riccati_interior_point) have no condensed QP to
    # export, time or compare by itself: the harness drives them through their own list.
    file(READ ${MPCGEN_GENERATED_DIR}/${name}/${name}.json manifest)
    string(JSON method ERROR_VARIABLE no_method GET "${manifest}" solver method)
    if(method STREQUAL "riccati_interior_point")
      list(APPEND MPCGEN_STAGEWISE_SOLVER_NAMES ${name})
    else()
      list(APPEND MPCGEN_SOLVER_NAMES ${name})
    endif()
  endif()
endforeach()

# `cmake --build build --target regenerate` rewrites generated/ from every description under
# examples/ with the freshly built generator (the only way generated/ is ever changed).
file(GLOB_RECURSE MPCGEN_EXAMPLE_DESCRIPTIONS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.yaml)
list(SORT MPCGEN_EXAMPLE_DESCRIPTIONS)
set(regenerate_commands "")
foreach(description IN LISTS MPCGEN_EXAMPLE_DESCRIPTIONS)
  get_filename_component(stem ${description} NAME_WE)
  list(APPEND regenerate_commands COMMAND $<TARGET_FILE:mpcgen> ${description} -o ${MPCGEN_GENERATED_DIR}/${stem})
endforeach()
add_custom_target(regenerate ${regenerate_commands} DEPENDS mpcgen
                  COMMENT "Regenerating generated/ from examples/**/*.yaml" VERBATIM)
