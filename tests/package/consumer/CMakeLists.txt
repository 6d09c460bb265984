# An outside project that uses an installed mpcgen, exactly as README's "CMake integration"
# shows; tests/package/install_and_consume.cmake configures, builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(mpcgen_consumer LANGUAGES CXX)

# MPCGEN_INCLUDE=<source>/cmake/mpcgen.cmake takes the other documented way in: include() the
# source tree's file, which finds the installed generator under CMAKE_PREFIX_PATH.
if(MPCGEN_INCLUDE)
  include(${MPCGEN_INCLUDE})
else()
  find_package(mpcgen 0.1 CONFIG REQUIRED)
endif()
message(STATUS "mpcgen generator: ${MPCGEN_EXECUTABLE}")
mpcgen_add_solver(cartpole_solver DESCRIPTION cartpole.yaml)
add_executable(cartpole_demo main.cpp)
target_link_libraries(cartpole_demo PRIVATE cartpole_solver)

# The same solver as a Python module (README "Python"): import cartpole; cartpole.Solver().
option(CONSUMER_PYTHON "also build the Python module of the solver" OFF)
if(CONSUMER_PYTHON)
  mpcgen_add_python_module(cartpole SOLVER cartpole_solver)
endif()

# And as an Octave MEX file (README "Octave"): [u, info] = cartpole(params).
option(CONSUMER_OCTAVE "also build the Octave MEX file of the solver" OFF)
if(CONSUMER_OCTAVE)
  mpcgen_add_octave_mex(cartpole_mex SOLVER cartpole_solver)
endif()
