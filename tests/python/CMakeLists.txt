# The Python modules (bindings/python, cmake/mpcgen_python.cmake) of two checked-in solvers, a
# linear one and a nonlinear one with a parameter, against the C++ solvers on recorded solves,
# and the closed-loop example script (examples/python/closed_loop.py) run headless.
# Python is found by tests/CMakeLists.txt.

set(MPCGEN_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python)
foreach(name double_integrator kin_lat_hp25 dyn_coupled_hp25 dyn_coupled_hp25_runtime)
  mpcgen_add_python_module(python_${name} SOLVER mpcgen_solver_${name} MODULE_NAME ${name})
  set_target_properties(python_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MPCGEN_PYTHON_MODULE_DIR})
endforeach()

add_executable(record_solves record_solves.cpp)
target_link_libraries(record_solves PRIVATE mpcgen_solver_double_integrator mpcgen_solver_kin_lat_hp25
                      nlohmann_json::nlohmann_json)
target_compile_options(record_solves PRIVATE -Wall -Wextra)

set(recording ${CMAKE_CURRENT_BINARY_DIR}/recorded_solves.json)
add_test(NAME python.record_solves COMMAND record_solves ${recording})
set_tests_properties(python.record_solves PROPERTIES FIXTURES_SETUP python_recording)

add_test(NAME python.modules
  COMMAND ${Python_EXECUTABLE} -m unittest -v test_solver_modules
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.modules PROPERTIES FIXTURES_REQUIRED python_recording
  ENVIRONMENT "PYTHONPATH=${MPCGEN_PYTHON_MODULE_DIR};MPCGEN_RECORDING=${recording};PYTHONDONTWRITEBYTECODE=1")

add_test(NAME python.closed_loop_example
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/closed_loop.py
          --output ${CMAKE_CURRENT_BINARY_DIR}/closed_loop.png)
set_tests_properties(python.closed_loop_example PROPERTIES
  ENVIRONMENT "PYTHONPATH=${MPCGEN_PYTHON_MODULE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")

# Run-time weights and limits from Python: defaults, changes, bad data and the literal twin.
add_test(NAME python.runtime_data
  COMMAND ${Python_EXECUTABLE} -m unittest -v test_runtime_data
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.runtime_data PROPERTIES
  ENVIRONMENT "PYTHONPATH=${MPCGEN_PYTHON_MODULE_DIR};PYTHONDONTWRITEBYTECODE=1")
