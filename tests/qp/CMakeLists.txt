# Tests and benchmark of the emitted dual active-set QP solver (templates/qp/dual_active_set.inc).
# Needs GTest (find_package(GTest) + include(GoogleTest)) and the mpcgen_ipopt_reference target
# (tests/reference) from the parent scope.

# The .inc compiled on its own with the warnings the emitted code must survive (double and float).
add_library(mpcgen_qp_strict_check OBJECT strict_compile_check.cpp)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(mpcgen_qp_strict_check PRIVATE
    -Wall -Wextra -Wpedantic -Werror -Wdouble-promotion -Wconversion -Wshadow -Wold-style-cast
    -Wfloat-equal -Wcast-qual -fno-exceptions -fno-rtti)
endif()

# (A sanitizer build leaves the strict compile out: it is a compile check, with nothing to run.)
add_executable(qp_test dual_active_set_test.cpp dual_active_set_scaling_test.cpp soft_rows_test.cpp)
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

# The Riccati interior-point OCP solver (templates/qp/riccati_interior_point.inc): its strict
# compile check (double and float, the emitted code's warning set) and its tests against Ipopt.
add_library(mpcgen_riccati_strict_check OBJECT riccati_strict_compile_check.cpp)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(mpcgen_riccati_strict_check PRIVATE
    -Wall -Wextra -Wpedantic -Werror -Wdouble-promotion -Wconversion -Wshadow -Wold-style-cast
    -Wfloat-equal -Wcast-qual -fno-exceptions -fno-rtti)
endif()
add_executable(riccati_ip_test riccati_interior_point_test.cpp)
if(NOT MPCGEN_SANITIZE)
  target_sources(riccati_ip_test PRIVATE $<TARGET_OBJECTS:mpcgen_riccati_strict_check>)
endif()
target_link_libraries(riccati_ip_test PRIVATE mpcgen_ipopt_reference GTest::gtest_main)
target_include_directories(riccati_ip_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(riccati_ip_test DISCOVERY_TIMEOUT 60)
