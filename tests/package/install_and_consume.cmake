# Installs this build into a fresh prefix, then configures, builds and runs the outside project
# consumer/ against that prefix only (find_package(mpcgen CONFIG)). Fails when any step fails or
# when the consumer picked up a generator outside the prefix.
# With -DPYTHON=<python3> the consumer also builds its Python module (mpcgen_add_python_module)
# and runs its closed loop from Python; with -DOCTAVE=<octave-cli> it builds the MEX file and
# solves once from Octave.
# With -DMPCGEN_SOURCE_DIR=<source> it also builds the C++ demo through include(<source>/cmake/mpcgen.cmake).
# cmake -DBUILD_DIR=... -DWORK_DIR=... -DCONSUMER_DIR=... [-DPYTHON=...] [-DOCTAVE=...]
#       [-DMPCGEN_SOURCE_DIR=...] -P install_and_consume.cmake
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${WORK_DIR}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${result}): ${command}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(file bin/mpcgen bin/mpcgen-solver-name lib/cmake/mpcgen/mpcgenConfig.cmake
             lib/cmake/mpcgen/mpcgenConfigVersion.cmake lib/cmake/mpcgen/mpcgen.cmake
             lib/cmake/mpcgen/mpcgen_python.cmake share/mpcgen/bindings/python/mpcgen_python_module.h
             lib/cmake/mpcgen/mpcgen_octave.cmake share/mpcgen/bindings/octave/mpcgen_octave_mex.h)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif()
endforeach()

set(consumer_args "")
if(PYTHON)
  list(APPEND consumer_args -DCONSUMER_PYTHON=ON -DPython_EXECUTABLE=${PYTHON})
endif()
if(OCTAVE)
  list(APPEND consumer_args -DCONSUMER_OCTAVE=ON)
endif()
# The outside project finds mpcgen through the prefix only (no package registry); it prints the
# generator it uses, which must be the installed one.
run(${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${consumer_build}" -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF ${consumer_args})
string(FIND "${last_output}" "mpcgen generator: ${prefix}/bin/mpcgen" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the consumer did not use the installed generator under ${prefix}")
endif()
run(${CMAKE_COMMAND} --build "${consumer_build}" -j2)
run("${consumer_build}/cartpole_demo")

# The same project through include(<source>/cmake/mpcgen.cmake) instead of find_package.
if(MPCGEN_SOURCE_DIR)
  set(include_build "${WORK_DIR}/include-build")
  run(${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${include_build}" -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_PREFIX_PATH=${prefix} -DMPCGEN_INCLUDE=${MPCGEN_SOURCE_DIR}/cmake/mpcgen.cmake)
  string(FIND "${last_output}" "mpcgen generator: ${prefix}/bin/mpcgen" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "include(mpcgen.cmake) did not find the installed generator under ${prefix}")
  endif()
  run(${CMAKE_COMMAND} --build "${include_build}" -j2 --target cartpole_demo)
  run("${include_build}/cartpole_demo")
endif()
if(PYTHON)
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${consumer_build} PYTHONDONTWRITEBYTECODE=1
      ${PYTHON} "${CONSUMER_DIR}/cartpole_loop.py")
endif()
if(OCTAVE)
  run(${OCTAVE} --no-init-file --no-window-system --path "${consumer_build}" "${CONSUMER_DIR}/cartpole_once.m")
endif()
