# GoogleTest suites, one folder per part of the project, all run by CTest.
foreach(part symbolic reference qp generator solver runtime bench embed fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
