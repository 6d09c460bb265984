# Fuzz targets (see README "Reliability"). Each target is one LLVMFuzzerTestOneInput; with
# -DMPCGEN_FUZZ=ON (clang) it is linked with libFuzzer, otherwise with replay_main.cpp, and ctest
# replays its seed corpus (corpus/<target>/) and every input that once failed
# (regressions/<target>/) through it.
set(MPCGEN_FUZZ_TARGETS fuzz_description fuzz_expression fuzz_qp_file fuzz_road_csv)

add_executable(fuzz_description fuzz_description.cpp)
target_link_libraries(fuzz_description PRIVATE mpcgen_core)
add_executable(fuzz_expression fuzz_expression.cpp)
target_link_libraries(fuzz_expression PRIVATE mpcgen_symbolic)
# The two readers are compiled in alone: the fuzzers need no solver, plant or Ipopt.
add_executable(fuzz_qp_file fuzz_qp_file.cpp ${PROJECT_SOURCE_DIR}/runtime/bench/src/qp_file.cpp)
target_include_directories(fuzz_qp_file PRIVATE ${PROJECT_SOURCE_DIR}/runtime/bench/include)
add_executable(fuzz_road_csv fuzz_road_csv.cpp ${PROJECT_SOURCE_DIR}/runtime/src/road/centre_line_csv.cpp
               ${PROJECT_SOURCE_DIR}/runtime/src/road/path.cpp ${PROJECT_SOURCE_DIR}/runtime/src/road/curvature.cpp)
target_include_directories(fuzz_road_csv PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include)

foreach(target IN LISTS MPCGEN_FUZZ_TARGETS)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(MPCGEN_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    endif()
    add_test(NAME fuzz.replay.${target} COMMAND ${target} ${inputs})
  endif()
endforeach()

# .ci/fuzz builds the four in one target, so make compiles them in parallel.
if(MPCGEN_FUZZ)
  add_custom_target(mpcgen_fuzz_targets)
  add_dependencies(mpcgen_fuzz_targets ${MPCGEN_FUZZ_TARGETS})
endif()
