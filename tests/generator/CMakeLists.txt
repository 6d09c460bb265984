# Tests of the generator (generator/): generated/ against a fresh generation, every malformed description in malformed/ through the
# mpcgen binary, deterministic output, atomic writes, templates failing on a missing tag, and
# the command line. Needs GTest (find_package(GTest) + include(GoogleTest)) from the parent.
include(GoogleTest)

add_executable(generator_test malformed_test.cpp generator_test.cpp golden_test.cpp smallest_eigenvalue_test.cpp)
target_link_libraries(generator_test PRIVATE mpcgen_core GTest::gtest_main)
target_compile_definitions(generator_test PRIVATE
  MPCGEN_EXECUTABLE="$<TARGET_FILE:mpcgen>"
  MALFORMED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/malformed"
  EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  GENERATED_DIR="${PROJECT_SOURCE_DIR}/generated")
target_compile_options(generator_test PRIVATE -Wall -Wextra)
add_dependencies(generator_test mpcgen)
# PRE_TEST: the malformed cases are listed when ctest runs, so a new file in malformed/ is a
# new test without rebuilding. The prefix makes `ctest -R generator` select them all.
gtest_discover_tests(generator_test TEST_PREFIX "generator." DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
