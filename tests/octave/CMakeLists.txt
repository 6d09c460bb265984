# The Octave MEX files (bindings/octave, cmake/mpcgen_octave.cmake) of the two solvers the Python
# tests use, against the same C++ recording (tests/python/record_solves), under octave-cli.
find_program(OCTAVE_CLI octave-cli REQUIRED)
foreach(name double_integrator kin_lat_hp25)
  mpcgen_add_octave_mex(octave_${name} SOLVER mpcgen_solver_${name})
endforeach()

add_test(NAME octave.mex
  COMMAND ${OCTAVE_CLI} --no-init-file --no-window-system --path ${CMAKE_CURRENT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/test_mex.m)
set_tests_properties(octave.mex PROPERTIES FIXTURES_REQUIRED python_recording
  ENVIRONMENT "MPCGEN_RECORDING=${PROJECT_BINARY_DIR}/tests/python/recorded_solves.json")

# Run-time weights and limits through params.data: dyn_coupled_hp25_runtime against its literal twin.
foreach(name dyn_coupled_hp25 dyn_coupled_hp25_runtime)
  mpcgen_add_octave_mex(octave_${name} SOLVER mpcgen_solver_${name})
endforeach()
add_test(NAME octave.runtime_data
  COMMAND ${OCTAVE_CLI} --no-init-file --no-window-system --path ${CMAKE_CURRENT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/test_runtime_data.m)
