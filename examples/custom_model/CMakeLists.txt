# Two lines add a generated controller to a CMake project: generate, then link.
mpcgen_add_solver(unicycle_solver DESCRIPTION unicycle.yaml)
add_executable(unicycle_demo main.cpp)
target_link_libraries(unicycle_demo PRIVATE unicycle_solver)

if(MPCGEN_BUILD_TESTS)
  add_test(NAME example.unicycle_demo COMMAND unicycle_demo)
endif()
