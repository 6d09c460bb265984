# Tests and benchmark of the emitted QP solvers: the dual active-set method of the condensed QP
# (templates/qp/dual_active_set.inc) and the Riccati interior point of the stage-wise QP
# (templates/qp/riccati_interior_point.inc). Needs GTest (find_package(GTest) +
# include(GoogleTest)) and the mpcgen_ipopt_reference target (tests/reference) from the parent scope.

# A solver's .inc compiled on its own with the warnings the emitted code must survive (double and
# float), as an object library the solver's test links.
function(mpcgen_qp_strict_check target source)
  add_library(${target} OBJECT ${source})
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE
      -Wall -Wextra -Wpedantic -Werror -Wdouble-promotion -Wconversion -Wshadow -Wold-style-cast
      -Wfloat-equal -Wcast-qual -fno-exceptions -fno-rtti)
  endif()
endfunction()
mpcgen_qp_strict_check(mpcgen_qp_strict_check strict_compile_check.cpp)

# (A sanitizer build leaves the strict compile out: it is a compile check, with nothing to run.)
add_executable(qp_test dual_active_set_test.cpp dual_active_set_scaling_test.cpp soft_rows_test.cpp
  steepest_edge_test.cpp)
# Its files spend their compile time instantiating the QP for many sizes, not in shared headers:
# as one unit they would only lose the parallel compile.
set_target_properties(qp_test PROPERTIES UNITY_BUILD OFF)
if(NOT MPCGEN_SANITIZE)
  target_sources(qp_test PRIVATE $<TARGET_OBJECTS:mpcgen_qp_strict_check>)
endif()
target_link_libraries(qp_test PRIVATE mpcgen_ipopt_reference GTest::gtest_main)
target_include_directories(qp_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(qp_test DISCOVERY_TIMEOUT 60)

# Not in a sanitizer build: instrumented timings measure nothing.
find_package(benchmark QUIET)
if(benchmark_FOUND AND NOT MPCGEN_SANITIZE)
  add_executable(qp_bench dual_active_set_bench.cpp)
  target_link_libraries(qp_bench PRIVATE mpcgen_ipopt_reference benchmark::benchmark)
  target_include_directories(qp_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
else()
  message(STATUS "Google Benchmark not found: qp_bench is not built")
endif()

# The Riccati interior-point solver: its strict compile check and its tests against Ipopt.
mpcgen_qp_strict_check(mpcgen_riccati_strict_check riccati_strict_compile_check.cpp)
add_executable(riccati_ip_test riccati_interior_point_test.cpp)
if(NOT MPCGEN_SANITIZE)
  target_sources(riccati_ip_test PRIVATE $<TARGET_OBJECTS:mpcgen_riccati_strict_check>)
endif()
target_link_libraries(riccati_ip_test PRIVATE mpcgen_ipopt_reference GTest::gtest_main)
target_include_directories(riccati_ip_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(riccati_ip_test DISCOVERY_TIMEOUT 60)
