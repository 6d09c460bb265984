# Install rules, the package config for find_package(mpcgen CONFIG) and the CPack Debian package.
# Installed: bin/mpcgen (the templates are compiled into it), bin/mpcgen-solver-name and
# lib/cmake/mpcgen/ (config, version, mpcgen.cmake and the binding functions), share/mpcgen/bindings/
# (the binding sources those functions compile).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# `cmake --install` and cpack install what `cmake --build` built (the generator and its name
# reader) without first bringing all targets up to date: "all" holds the cross-compiled and
# qemu-run embedded checks, whose commands rerun every time (package.debian took 258 s of the
# test suite with the dependency, most of it rebuilding them).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(MPCGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mpcgen)
set(MPCGEN_INSTALL_BINDINGSDIR ${CMAKE_INSTALL_DATADIR}/mpcgen/bindings)
install(TARGETS mpcgen mpcgen-solver-name RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mpcgenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mpcgenConfig.cmake
  INSTALL_DESTINATION ${MPCGEN_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_BINDIR MPCGEN_INSTALL_BINDINGSDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mpcgenConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/mpcgenConfig.cmake
  ${PROJECT_BINARY_DIR}/mpcgenConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/mpcgen.cmake
  ${PROJECT_SOURCE_DIR}/cmake/mpcgen_python.cmake
  ${PROJECT_SOURCE_DIR}/cmake/mpcgen_octave.cmake
  DESTINATION ${MPCGEN_INSTALL_CMAKEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/bindings/ DESTINATION ${MPCGEN_INSTALL_BINDINGSDIR})

if(PROJECT_IS_TOP_LEVEL)
  set(CPACK_PACKAGE_NAME mpcgen)
  set(CPACK_PACKAGE_VENDOR mpcgen)
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "generator of allocation-free C++ MPC solvers, with its CMake package")
  set(CPACK_PACKAGE_CONTACT "mpcgen maintainers")
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION devel)
  # The run-time libraries (GiNaC, CLN, yaml-cpp) are found by dpkg-shlibdeps from the binaries.
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "cmake, g++")
  include(CPack)
endif()
