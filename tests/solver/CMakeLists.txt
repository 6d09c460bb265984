# Tests of the checked-in thesis solvers (generated/): condensing against a dense Eigen
# construction, Jacobians against finite differences and hand-written thesis models, QP
# solutions against Ipopt, status handling, no heap use, and a strict stand-alone compile.
set(thesis_solvers "")
foreach(name IN LISTS MPCGEN_SOLVER_NAMES)
  list(APPEND thesis_solvers mpcgen_solver_${name})
endforeach()

# The emitted code's contract: it compiles warning-free with the strict flags, no exceptions, no
# RTTI (the checked-in solvers' libraries get these flags in cmake/generated_solvers.cmake, the
# test problems' here) and on its own, with no include path (strict_compile.<name>: a syntax-only
# compile of the folder's .cpp, which takes a second; the libraries give the full compile).
# A sanitizer build leaves both out: it builds the same code instrumented, and its compile says
# nothing more about the contract.
set(MPCGEN_STRICT_FLAGS -Wall -Wextra -Werror -Wshadow -fno-exceptions -fno-rtti)
function(mpcgen_strict_solver_checks name folder)
  if(MPCGEN_SANITIZE)
    return()
  endif()
  if(TARGET test_solver_${name})
    target_compile_options(test_solver_${name} PRIVATE ${MPCGEN_STRICT_FLAGS})
  endif()
  add_test(NAME strict_compile.${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 ${MPCGEN_STRICT_FLAGS} -fsyntax-only ${folder}/${name}.cpp)
endfunction()

# The test references' code, compiled once: inline in their headers, the JSON parser of
# solver_access.h and the Eigen expressions of dense_reference.h and mpc_reference.h cost every
# including test seconds of compile time.
add_library(mpcgen_solver_access STATIC solver_access.cpp dense_reference.cpp)
target_link_libraries(mpcgen_solver_access PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(mpcgen_solver_access PRIVATE MPCGEN_GENERATED_DIR="${MPCGEN_GENERATED_DIR}")
add_library(mpcgen_mpc_reference STATIC mpc_reference.cpp)
target_link_libraries(mpcgen_mpc_reference PUBLIC Eigen3::Eigen mpcgen_ipopt_reference)

# The solvers of variants.h and those the deadline and terminal-weight tests include by name.
set(solver_test_solvers "")
foreach(name double_integrator dyn_coupled_hp25 dyn_coupled_robust dyn_lat_hp25 kin_coupled_hp25 kin_lat_hp10
             kin_lat_hp25 kin_lat_hp30 kin_lat_robust kin_lat_robust_riccati kin_coupled_robust dyn_lat_robust unicycle
             unicycle_park_shifted axis_riccati_tail axis_jerk_hp40 dyn_coupled_hp25_free kin_lat_hp25_float kin_lat_hp25_free)
  list(APPEND solver_test_solvers mpcgen_solver_${name})
endforeach()
# A sanitizer build keeps the tests of status handling, deadlines and terminal weights and leaves
# out the numerical comparisons (condensing against Eigen, Jacobians against finite differences,
# footprints, unequal stages): they run the same emitted code as the kept ones, and take two
# thirds of this executable's instrumented compile (.ci/sanitize, README "Reliability").
set(solver_test_sources behaviour_test.cpp terminal_riccati_test.cpp deadline_test.cpp)
if(NOT MPCGEN_SANITIZE)
  list(APPEND solver_test_sources condensing_test.cpp jacobian_test.cpp footprint_test.cpp stage_duration_test.cpp)
endif()
add_executable(solver_test ${solver_test_sources})
target_link_libraries(solver_test PRIVATE ${solver_test_solvers} mpcgen_solver_access GTest::gtest_main)
gtest_discover_tests(solver_test DISCOVERY_TIMEOUT 60)

# Not in a sanitizer build: it spends its time in Ipopt on thousands of reference QPs, and the
# solver code it runs is exercised under the sanitizers by the other solver tests.
if(NOT MPCGEN_SANITIZE)
  add_executable(solver_ipopt_test qp_ipopt_test.cpp)
  target_link_libraries(solver_ipopt_test PRIVATE ${thesis_solvers} mpcgen_ipopt_reference mpcgen_solver_access GTest::gtest_main)
  gtest_discover_tests(solver_ipopt_test DISCOVERY_TIMEOUT 60)
endif()

# Its own executable: it replaces the global operator new and malloc. Not in a sanitizer build:
# AddressSanitizer must own malloc itself (its runtime aborts at start-up when replaced).
if(NOT MPCGEN_SANITIZE)
  add_executable(no_allocation_test no_allocation_test.cpp)
  target_link_libraries(no_allocation_test PRIVATE ${thesis_solvers} GTest::gtest_main)
  gtest_discover_tests(no_allocation_test DISCOVERY_TIMEOUT 60)
endif()

foreach(name IN LISTS MPCGEN_SOLVER_NAMES MPCGEN_STAGEWISE_SOLVER_NAMES)
  mpcgen_strict_solver_checks(${name} ${MPCGEN_GENERATED_DIR}/${name})
endforeach()

# The problem-class options, each on a small linear test problem generated at build time,
# against Ipopt on a dense formulation written in the test (tests/solver/mpc_reference.h);
# move blocking (horizon.blocks, the blocked_* problems) among them.
set(problem_class_solvers "")
foreach(problem change_cost_applied change_cost_free rate_first_soft tracker_r0 tracker_r0_singular blocked_change_cost
                blocked_first_soft blocked_as_control_horizon blocked_stages)
  mpcgen_add_solver(test_solver_${problem} DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/problems/${problem}.yaml)
  list(APPEND problem_class_solvers test_solver_${problem})
endforeach()
add_executable(problem_class_test problem_class_test.cpp)
target_link_libraries(problem_class_test PRIVATE ${problem_class_solvers} mpcgen_mpc_reference GTest::gtest_main)
gtest_discover_tests(problem_class_test DISCOVERY_TIMEOUT 60)
foreach(problem change_cost_applied change_cost_free rate_first_soft tracker_r0 tracker_r0_singular blocked_change_cost
                blocked_first_soft blocked_as_control_horizon blocked_stages)
  mpcgen_strict_solver_checks(${problem} ${CMAKE_CURRENT_BINARY_DIR}/mpcgen/${problem})
endforeach()

# The Riccati interior-point method (solver.method: riccati_interior_point): twins of checked-in
# solvers and of the problem-class problems, the same descriptions with the other method
# (cmake/description_variants.cmake), against the condensed method and against Ipopt.
function(mpcgen_stagewise_twin target description name)
  mpcgen_description_variant(${CMAKE_CURRENT_BINARY_DIR}/twins/${name}_ipm.yaml FROM ${description} NAME ${name}_ipm
                             METHOD riccati_interior_point)
  mpcgen_add_solver(${target} DESCRIPTION ${CMAKE_CURRENT_BINARY_DIR}/twins/${name}_ipm.yaml)
  mpcgen_strict_solver_checks(${name}_ipm ${CMAKE_CURRENT_BINARY_DIR}/mpcgen/${name}_ipm)
endfunction()
set(stagewise_twins dyn_coupled_hp25 dyn_coupled_hp25_row_soft dyn_coupled_hp25_runtime dyn_coupled_hp25_shifted
                    dyn_lat_hp25_free kin_coupled_hp25 kin_lat_hp25_riccati kin_lat_hp25_float)
if(MPCGEN_BUILD_SIMULATOR)
  set(stagewise_solvers "")
  foreach(name IN LISTS stagewise_twins)
    file(GLOB_RECURSE description ${PROJECT_SOURCE_DIR}/examples/${name}.yaml)
    list(LENGTH description found)
    if(NOT found EQUAL 1)
      message(FATAL_ERROR "tests/solver: expected one examples/**/${name}.yaml, found '${description}'")
    endif()
    mpcgen_stagewise_twin(test_solver_${name}_ipm ${description} ${name})
    list(APPEND stagewise_solvers test_solver_${name}_ipm mpcgen_solver_${name})
  endforeach()
  add_executable(stagewise_test stagewise_test.cpp)
  target_link_libraries(stagewise_test PRIVATE ${stagewise_solvers} GTest::gtest_main)
  target_include_directories(stagewise_test PRIVATE ${PROJECT_SOURCE_DIR}/runtime/bench/include)  # mpcbench/twin_input.h
  gtest_discover_tests(stagewise_test DISCOVERY_TIMEOUT 60)
  if(TARGET no_allocation_test)
    target_link_libraries(no_allocation_test PRIVATE test_solver_dyn_coupled_hp25_ipm test_solver_dyn_coupled_hp25_row_soft_ipm
                                                     test_solver_kin_lat_hp25_float_ipm)
  endif()
endif()
# A sanitizer build keeps two twins (shared slacks, a soft first step, move blocking, unequal
# stages, S): the others run the same emitted code and would add a third to its problem-class time.
if(MPCGEN_SANITIZE)
  set(problem_class_twins rate_first_soft blocked_stages)
else()
  set(problem_class_twins change_cost_applied change_cost_free rate_first_soft tracker_r0 blocked_change_cost
                          blocked_first_soft blocked_stages)
  target_compile_definitions(problem_class_test PRIVATE MPCGEN_ALL_PROBLEM_CLASS_TWINS)
endif()
foreach(problem IN LISTS problem_class_twins)
  mpcgen_stagewise_twin(test_solver_${problem}_ipm ${CMAKE_CURRENT_SOURCE_DIR}/problems/${problem}.yaml ${problem})
  target_link_libraries(problem_class_test PRIVATE test_solver_${problem}_ipm)
endforeach()

# Run-time problem data: runtime_data.yaml against its literal twin, Ipopt and bad data.
foreach(problem runtime_data runtime_literal runtime_limits_only runtime_riccati runtime_riccati_literal runtime_per_row
                runtime_per_row_literal)
  mpcgen_add_solver(test_solver_${problem} DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/problems/${problem}.yaml)
  mpcgen_strict_solver_checks(${problem} ${CMAKE_CURRENT_BINARY_DIR}/mpcgen/${problem})
endforeach()
add_executable(runtime_data_test runtime_data_test.cpp)
target_link_libraries(runtime_data_test PRIVATE test_solver_runtime_data test_solver_runtime_literal
                                                test_solver_runtime_riccati test_solver_runtime_riccati_literal
                                                test_solver_runtime_per_row test_solver_runtime_per_row_literal mpcgen_ipopt_reference
                                                GTest::gtest_main)
gtest_discover_tests(runtime_data_test DISCOVERY_TIMEOUT 60)

# General stage rows and rows on z_Hp (constraints.general, constraints.terminal_*), against Ipopt.
set(constraint_row_problems general_rows terminal_rows soft_rows soft_rows_per_row general_rows_blocked)
set(constraint_row_solvers "")
foreach(problem IN LISTS constraint_row_problems)
  mpcgen_add_solver(test_solver_${problem} DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/problems/${problem}.yaml)
  list(APPEND constraint_row_solvers test_solver_${problem})
  mpcgen_strict_solver_checks(${problem} ${CMAKE_CURRENT_BINARY_DIR}/mpcgen/${problem})
endforeach()
# and the same problems with the stage-wise method (their *_ipm twins), against the same Ipopt references.
foreach(problem IN LISTS constraint_row_problems)
  mpcgen_stagewise_twin(test_solver_${problem}_ipm ${CMAKE_CURRENT_SOURCE_DIR}/problems/${problem}.yaml ${problem})
  list(APPEND constraint_row_solvers test_solver_${problem}_ipm)
endforeach()
add_executable(constraint_rows_test constraint_rows_test.cpp)
target_link_libraries(constraint_rows_test PRIVATE ${constraint_row_solvers} mpcgen_mpc_reference GTest::gtest_main)
gtest_discover_tests(constraint_rows_test DISCOVERY_TIMEOUT 60)

# The shifted warm start's map of QP rows and variables one stage earlier, on every kind of row.
add_executable(shifted_warm_start_test shifted_warm_start_test.cpp)
target_link_libraries(shifted_warm_start_test PRIVATE test_solver_general_rows test_solver_terminal_rows
                                                      test_solver_soft_rows_per_row mpcgen_solver_kin_lat_hp25_free
                                                      mpcgen_solver_dyn_coupled_hp25 mpcgen_solver_axis_jerk_hp40 GTest::gtest_main)
gtest_discover_tests(shifted_warm_start_test DISCOVERY_TIMEOUT 60)

# The racing example in closed loop on a track-coordinate plant with curves.
if(TARGET mpcgen_solver_racing_ltv)
  add_executable(racing_closed_loop_test racing_closed_loop_test.cpp)
  target_link_libraries(racing_closed_loop_test PRIVATE mpcgen_solver_racing_ltv GTest::gtest_main)
  gtest_discover_tests(racing_closed_loop_test DISCOVERY_TIMEOUT 60)
endif()

# The axis tracker example (R = 0, S) through point-to-point moves on an exact plant.
if(TARGET mpcgen_solver_axis_jerk_hp40)
  add_executable(axis_tracker_closed_loop_test axis_tracker_closed_loop_test.cpp)
  target_link_libraries(axis_tracker_closed_loop_test PRIVATE mpcgen_solver_axis_jerk_hp40 GTest::gtest_main)
  # mpcbench's point-to-point targets (a header of constants only)
  target_include_directories(axis_tracker_closed_loop_test PRIVATE ${PROJECT_SOURCE_DIR}/runtime/bench/include)
  gtest_discover_tests(axis_tracker_closed_loop_test DISCOVERY_TIMEOUT 60)
endif()
# solver.linearization / solver.sqp_iterations: the unicycle parking of examples/shifted_linearization/
# (both modes, checked in) and an SQP test problem generated at build time, against Ipopt on the
# dense formulation and in closed loop.
mpcgen_add_solver(test_solver_unicycle_park_sqp DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/problems/unicycle_park_sqp.yaml)
add_executable(shifted_linearization_test shifted_linearization_test.cpp)
target_link_libraries(shifted_linearization_test PRIVATE mpcgen_solver_unicycle_park_shifted mpcgen_solver_unicycle_park_reference
                      test_solver_unicycle_park_sqp mpcgen_mpc_reference GTest::gtest_main)
gtest_discover_tests(shifted_linearization_test DISCOVERY_TIMEOUT 60)
mpcgen_strict_solver_checks(unicycle_park_sqp ${CMAKE_CURRENT_BINARY_DIR}/mpcgen/unicycle_park_sqp)
