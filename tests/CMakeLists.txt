# GoogleTest suites, one folder per part of the project, all run by CTest.
# A sanitizer build leaves out embed/: it cross-compiles for Cortex-M and aarch64 and runs under
# qemu, where none of the host code the sanitizers instrument runs.
foreach(part symbolic reference qp generator solver runtime bench embed fuzz)
  if(part STREQUAL "embed" AND (MPCGEN_SANITIZE OR MPCGEN_FUZZ))
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
