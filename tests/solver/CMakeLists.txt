# Tests of the checked-in thesis solvers (generated/): condensing against a dense Eigen
# construction, Jacobians against finite differences and hand-written thesis models, QP
# solutions against Ipopt, status handling, no heap use, and a strict stand-alone compile.
set(thesis_solvers "")
foreach(name IN LISTS MPCGEN_SOLVER_NAMES)
  list(APPEND thesis_solvers mpcgen_solver_${name})
endforeach()

add_executable(solver_test condensing_test.cpp jacobian_test.cpp behaviour_test.cpp footprint_test.cpp
                           stage_duration_test.cpp terminal_riccati_test.cpp deadline_test.cpp)
target_link_libraries(solver_test PRIVATE ${thesis_solvers} Eigen3::Eigen nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(solver_test PRIVATE MPCGEN_GENERATED_DIR="${MPCGEN_GENERATED_DIR}")
gtest_discover_tests(solver_test DISCOVERY_TIMEOUT 60)

# Not in a sanitizer build: it spends its time in Ipopt on thousands of reference QPs, and the
# solver code it runs is exercised under the sanitizers by the other solver tests.
if(NOT MPCGEN_SANITIZE)
  add_executable(solver_ipopt_test qp_ipopt_test.cpp)
  target_link_libraries(solver_ipopt_test PRIVATE ${thesis_solvers} mpcgen_ipopt_reference nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(solver_ipopt_test PRIVATE MPCGEN_GENERATED_DIR="${MPCGEN_GENERATED_DIR}")
  gtest_discover_tests(solver_ipopt_test DISCOVERY_TIMEOUT 60)
endif()

# Its own executable: it replaces the global operator new and malloc. Not in a sanitizer build:
# AddressSanitizer must own malloc itself (its runtime aborts at start-up when replaced).
if(NOT MPCGEN_SANITIZE)
  add_executable(no_allocation_test no_allocation_test.cpp)
  target_link_libraries(no_allocation_test PRIVATE ${thesis_solvers} GTest::gtest_main)
  gtest_discover_tests(no_allocation_test DISCOVERY_TIMEOUT 60)
endif()

# Each emitted folder compiles on its own with the emitted code's contract and no include path.
foreach(name IN LISTS MPCGEN_SOLVER_NAMES)
  add_test(NAME strict_compile.${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -O2 -Wall -Wextra -Werror -Wshadow -fno-exceptions -fno-rtti
                   -c ${MPCGEN_GENERATED_DIR}/${name}/${name}.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/strict_${name}.o)
endforeach()

# The problem-class options, each on a small linear test problem generated at build time,
# against Ipopt on a dense formulation written in the test (tests/solver/mpc_reference.h).
set(problem_class_solvers "")
foreach(problem change_cost_applied change_cost_free rate_first_soft tracker_r0 tracker_r0_singular)
  mpcgen_add_solver(test_solver_${problem} DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/problems/${problem}.yaml)
  list(APPEND problem_class_solvers test_solver_${problem})
endforeach()
add_executable(problem_class_test problem_class_test.cpp)
target_link_libraries(problem_class_test PRIVATE ${problem_class_solvers} mpcgen_ipopt_reference GTest::gtest_main)
gtest_discover_tests(problem_class_test DISCOVERY_TIMEOUT 60)
foreach(problem change_cost_applied change_cost_free rate_first_soft tracker_r0 tracker_r0_singular)
  add_test(NAME strict_compile.${problem}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -O2 -Wall -Wextra -Werror -Wshadow -fno-exceptions -fno-rtti
                   -c ${CMAKE_CURRENT_BINARY_DIR}/mpcgen/${problem}/${problem}.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/strict_${problem}.o)
endforeach()

# Run-time problem data: runtime_data.yaml against its literal twin, Ipopt and bad data.
foreach(problem runtime_data runtime_literal runtime_limits_only runtime_riccati runtime_riccati_literal)
  mpcgen_add_solver(test_solver_${problem} DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/problems/${problem}.yaml)
  add_test(NAME strict_compile.${problem}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -O2 -Wall -Wextra -Werror -Wshadow -fno-exceptions -fno-rtti
                   -c ${CMAKE_CURRENT_BINARY_DIR}/mpcgen/${problem}/${problem}.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/strict_${problem}.o)
endforeach()
add_executable(runtime_data_test runtime_data_test.cpp)
target_link_libraries(runtime_data_test PRIVATE test_solver_runtime_data test_solver_runtime_literal
                                                test_solver_runtime_riccati test_solver_runtime_riccati_literal mpcgen_ipopt_reference
                                                GTest::gtest_main)
gtest_discover_tests(runtime_data_test DISCOVERY_TIMEOUT 60)

# General stage rows and rows on z_Hp (constraints.general, constraints.terminal_*), against Ipopt.
set(constraint_row_problems general_rows terminal_rows soft_rows)
set(constraint_row_solvers "")
foreach(problem IN LISTS constraint_row_problems)
  mpcgen_add_solver(test_solver_${problem} DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/problems/${problem}.yaml)
  list(APPEND constraint_row_solvers test_solver_${problem})
  add_test(NAME strict_compile.${problem}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -O2 -Wall -Wextra -Werror -Wshadow -fno-exceptions -fno-rtti
                   -c ${CMAKE_CURRENT_BINARY_DIR}/mpcgen/${problem}/${problem}.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/strict_${problem}.o)
endforeach()
add_executable(constraint_rows_test constraint_rows_test.cpp)
target_link_libraries(constraint_rows_test PRIVATE ${constraint_row_solvers} mpcgen_ipopt_reference GTest::gtest_main)
gtest_discover_tests(constraint_rows_test DISCOVERY_TIMEOUT 60)

# The racing example in closed loop on a track-coordinate plant with curves.
if(TARGET mpcgen_solver_racing_ltv)
  add_executable(racing_closed_loop_test racing_closed_loop_test.cpp)
  target_link_libraries(racing_closed_loop_test PRIVATE mpcgen_solver_racing_ltv GTest::gtest_main)
  gtest_discover_tests(racing_closed_loop_test DISCOVERY_TIMEOUT 60)
endif()
# solver.linearization / solver.sqp_iterations: the unicycle parking of examples/shifted_linearization/
# (both modes, checked in) and an SQP test problem generated at build time, against Ipopt on the
# dense formulation and in closed loop.
mpcgen_add_solver(test_solver_unicycle_park_sqp DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/problems/unicycle_park_sqp.yaml)
add_executable(shifted_linearization_test shifted_linearization_test.cpp)
target_link_libraries(shifted_linearization_test PRIVATE mpcgen_solver_unicycle_park_shifted mpcgen_solver_unicycle_park_reference
                      test_solver_unicycle_park_sqp mpcgen_ipopt_reference GTest::gtest_main)
gtest_discover_tests(shifted_linearization_test DISCOVERY_TIMEOUT 60)
add_test(NAME strict_compile.unicycle_park_sqp
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -O2 -Wall -Wextra -Werror -Wshadow -fno-exceptions -fno-rtti
                 -c ${CMAKE_CURRENT_BINARY_DIR}/mpcgen/unicycle_park_sqp/unicycle_park_sqp.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/strict_unicycle_park_sqp.o)
