# Tests of the symbolic front end (generator/symbolic).
include(GoogleTest)

add_executable(symbolic_test
  cpp_literal_test.cpp
  cse_printer_test.cpp
  double_evaluation_test.cpp
  expression_parser_test.cpp
  units_test.cpp
)
target_link_libraries(symbolic_test PRIVATE mpcgen_symbolic GTest::gtest_main)
target_compile_options(symbolic_test PRIVATE -Wall -Wextra)
gtest_discover_tests(symbolic_test)
