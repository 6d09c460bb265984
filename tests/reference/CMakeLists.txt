# Ipopt reference QP solver (tests and benchmarks only). Needs, from the top level:
#   pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt) and find_package(Eigen3).
add_library(mpcgen_ipopt_reference STATIC ipopt_qp.cpp ipopt_qp.h)
target_include_directories(mpcgen_ipopt_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpcgen_ipopt_reference PUBLIC Eigen3::Eigen PRIVATE PkgConfig::IPOPT)
target_compile_features(mpcgen_ipopt_reference PUBLIC cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(mpcgen_ipopt_reference PRIVATE -Wall -Wextra)
endif()
