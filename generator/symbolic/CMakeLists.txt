# Symbolic front end: expression and unit parsing, C++ printing with CSE.
add_library(mpcgen_symbolic STATIC
  canonical_form.cpp
  real_abs.cpp
  cpp_literal.cpp
  cse_printer.cpp
  derivative_domain.cpp
  double_evaluation.cpp
  exact_to_double.cpp
  expression_parser.cpp
  function_table.cpp
  number_scanner.cpp
  units.cpp
)
# Consumers include "symbolic/expression_parser.h" etc.
target_include_directories(mpcgen_symbolic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(mpcgen_symbolic PUBLIC PkgConfig::GINAC)
target_compile_features(mpcgen_symbolic PUBLIC cxx_std_17)
target_compile_options(mpcgen_symbolic PRIVATE -Wall -Wextra)
