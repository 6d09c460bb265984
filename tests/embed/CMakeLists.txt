# Embedded targets (issue 5): the single-precision solvers against the double ones on the host,
# the bare-metal program of examples/embed/ on Cortex-M7 (double) and Cortex-M4F (float) under
# qemu-system-arm, the same check and the host solver suite cross-built for aarch64 under
# qemu-aarch64, and the footprint report. Registered from tests/CMakeLists.txt; needs GTest and the
# runtime (mpcgen_sim).

add_executable(embed_float_test float_agreement_test.cpp)
target_link_libraries(embed_float_test PRIVATE mpcgen_solver_dyn_coupled_hp25 mpcgen_solver_dyn_coupled_hp25_float
                      mpcgen_solver_kin_lat_hp25 mpcgen_solver_kin_lat_hp25_float mpcgen_sim GTest::gtest_main)
target_compile_options(embed_float_test PRIVATE -Wall -Wextra)
gtest_discover_tests(embed_float_test TEST_PREFIX "embed." DISCOVERY_TIMEOUT 60)

# The recorded cases of the cross-built checks, as headers with hex-float literals.
add_executable(embed_make_cases make_cases.cpp)
target_link_libraries(embed_make_cases PRIVATE mpcgen_solver_dyn_coupled_hp25 mpcgen_solver_dyn_coupled_hp25_float
                      mpcgen_solver_kin_lat_hp25 mpcgen_solver_kin_lat_hp25_float mpcgen_solver_dyn_coupled_hp100_ipm
                      mpcgen_sim)
target_compile_options(embed_make_cases PRIVATE -Wall -Wextra)

# Host strict compile of the float solvers: no silent double promotion in the emitted code (a
# front-end warning, so a syntax-only compile finds it).
foreach(name dyn_coupled_hp25_float kin_lat_hp25_float)
  add_test(NAME embed.strict_float_compile.${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -Wall -Wextra -Werror -Wshadow -Wdouble-promotion
                   -fno-exceptions -fno-rtti -fsyntax-only ${MPCGEN_GENERATED_DIR}/${name}/${name}.cpp)
endforeach()

# --- cross builds --------------------------------------------------------------------------
# The cross tools come from .ci/install-deps (gcc-arm-none-eabi, libstdc++-arm-none-eabi-newlib,
# qemu-system-arm, g++-aarch64-linux-gnu, qemu-user). A missing tool does not break the host
# build: its tests are registered as failing with the package to install.
set(embed_dir ${PROJECT_SOURCE_DIR}/examples/embed)
set(embed_cases 10)  # recorded inputs per solver
set(embed_out ${CMAKE_CURRENT_BINARY_DIR})
find_program(MPCGEN_ARM_CXX arm-none-eabi-g++)
find_program(MPCGEN_ARM_SIZE arm-none-eabi-size)
find_program(MPCGEN_ARM_NM arm-none-eabi-nm)
find_program(MPCGEN_QEMU_ARM qemu-system-arm)
find_program(MPCGEN_AARCH64_CXX aarch64-linux-gnu-g++)
find_program(MPCGEN_QEMU_AARCH64 qemu-aarch64)

function(embed_missing_tool test tool package)
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} -E echo "${tool} not found: install ${package} (.ci/install-deps)")
  set_tests_properties(${test} PROPERTIES WILL_FAIL TRUE)
endfunction()

set(embed_solvers dyn_coupled_hp25 kin_lat_hp25 dyn_coupled_hp25_float kin_lat_hp25_float dyn_coupled_hp100_ipm)
set(embed_case_headers "")
foreach(name IN LISTS embed_solvers)
  add_custom_command(OUTPUT ${embed_out}/cases/embed_cases_${name}.h
                     COMMAND embed_make_cases ${name} ${embed_cases} ${embed_out}/cases/embed_cases_${name}.h
                     DEPENDS embed_make_cases
                     COMMENT "Recording ${embed_cases} corner inputs for ${name}" VERBATIM)
  list(APPEND embed_case_headers ${embed_out}/cases/embed_cases_${name}.h)
endforeach()
file(MAKE_DIRECTORY ${embed_out}/cases)

set(embed_flags -std=c++17 -O2 -Wall -Wextra -Werror -Wdouble-promotion -fno-exceptions -fno-rtti
    -fno-threadsafe-statics -ffunction-sections -fdata-sections)

# embed_cross(<elf> <compiler> <flags...> SOLVERS <names...> SOURCES <files...> LINK <flags...>)
function(embed_cross elf compiler)
  cmake_parse_arguments(ARG "" "" "FLAGS;SOLVERS;SOURCES;LINK" ${ARGN})
  set(sources ${ARG_SOURCES})
  set(includes -I${embed_out}/cases -I${embed_dir})
  set(depends ${ARG_SOURCES} ${embed_case_headers} ${embed_dir}/semihosting.h ${embed_dir}/mps2.ld)
  foreach(name IN LISTS ARG_SOLVERS)
    list(APPEND sources ${MPCGEN_GENERATED_DIR}/${name}/${name}.cpp)
    list(APPEND includes -I${MPCGEN_GENERATED_DIR}/${name})
    list(APPEND depends ${MPCGEN_GENERATED_DIR}/${name}/${name}.cpp ${MPCGEN_GENERATED_DIR}/${name}/${name}.h)
  endforeach()
  get_filename_component(elf_name ${elf} NAME)
  add_custom_command(OUTPUT ${elf}
                     COMMAND ${compiler} ${ARG_FLAGS} ${includes} ${sources} ${ARG_LINK} -o ${elf}
                     DEPENDS ${depends} WORKING_DIRECTORY ${embed_out}
                     COMMENT "Cross-building ${elf_name}" VERBATIM)
endfunction()

# Cortex-M: one image per CPU with both variants, one small image per variant for the footprint.
set(arm_link -nostartfiles -T ${embed_dir}/mps2.ld -Wl,--gc-sections --specs=nano.specs -lm)
set(cm7_flags -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard)
set(cm4_flags -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard)
set(embed_images "")
if(MPCGEN_ARM_CXX AND MPCGEN_QEMU_ARM)
  embed_cross(${embed_out}/embed_check_cm7.elf ${MPCGEN_ARM_CXX} FLAGS ${cm7_flags} ${embed_flags} -DEMBED_DOUBLE
              -DEMBED_STAGEWISE SOLVERS dyn_coupled_hp25 kin_lat_hp25 dyn_coupled_hp100_ipm
              SOURCES ${embed_dir}/embed_check.cpp ${embed_dir}/startup.cpp LINK ${arm_link})
  embed_cross(${embed_out}/embed_check_cm4f.elf ${MPCGEN_ARM_CXX} FLAGS ${cm4_flags} ${embed_flags} -DEMBED_FLOAT
              SOLVERS dyn_coupled_hp25_float kin_lat_hp25_float SOURCES ${embed_dir}/embed_check.cpp ${embed_dir}/startup.cpp
              LINK ${arm_link})
  list(APPEND embed_images ${embed_out}/embed_check_cm7.elf ${embed_out}/embed_check_cm4f.elf)
  set(qemu_cm7 ${MPCGEN_QEMU_ARM} -M mps2-an500 -cpu cortex-m7 -semihosting -nographic -monitor none -serial none)
  set(qemu_cm4 ${MPCGEN_QEMU_ARM} -M mps2-an386 -cpu cortex-m4 -semihosting -nographic -monitor none -serial none)
  add_test(NAME embed.qemu_cortex_m7_double COMMAND ${qemu_cm7} -kernel ${embed_out}/embed_check_cm7.elf)
  add_test(NAME embed.qemu_cortex_m4f_float COMMAND ${qemu_cm4} -kernel ${embed_out}/embed_check_cm4f.elf)
  set_tests_properties(embed.qemu_cortex_m7_double PROPERTIES
                       TIMEOUT 120 PASS_REGULAR_EXPRESSION "\n30 passed, 0 failed" FAIL_REGULAR_EXPRESSION "FAIL")
  set_tests_properties(embed.qemu_cortex_m4f_float PROPERTIES
                       TIMEOUT 120 PASS_REGULAR_EXPRESSION "\n20 passed, 0 failed" FAIL_REGULAR_EXPRESSION "FAIL")
  # No heap: the image must not contain malloc or the _sbrk it would need.
  add_test(NAME embed.cortex_m_no_heap
           COMMAND ${CMAKE_COMMAND} -DNM=${MPCGEN_ARM_NM} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap.cmake
                   ${embed_out}/embed_check_cm7.elf ${embed_out}/embed_check_cm4f.elf)

  # Footprint images: the solver called on static objects, nothing else (examples/embed/footprint_main.cpp).
  foreach(variant dyn_coupled_hp25 kin_lat_hp25)
    foreach(precision double float)
      if(precision STREQUAL "float")
        set(name ${variant}_float)
        set(flags ${cm4_flags})
        set(cpu cm4f)
      else()
        set(name ${variant})
        set(flags ${cm7_flags})
        set(cpu cm7)
      endif()
      set(fp_dir ${embed_out}/footprint_${name})
      file(MAKE_DIRECTORY ${fp_dir})
      embed_cross(${fp_dir}/${name}_${cpu}.elf ${MPCGEN_ARM_CXX} FLAGS ${flags} ${embed_flags} -fstack-usage
                  -DEMBED_SOLVER=${name} SOLVERS ${name} SOURCES ${embed_dir}/footprint_main.cpp ${embed_dir}/startup.cpp
                  LINK ${arm_link} -Wl,-Map=${fp_dir}/${name}.map)
      list(APPEND embed_images ${fp_dir}/${name}_${cpu}.elf)
    endforeach()
  endforeach()
else()
  embed_missing_tool(embed.qemu_cortex_m7_double "arm-none-eabi-g++ / qemu-system-arm"
                     "gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm")
  embed_missing_tool(embed.qemu_cortex_m4f_float "arm-none-eabi-g++ / qemu-system-arm"
                     "gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm")
endif()

# aarch64 Linux: the same check, hosted, double and float solvers in one program.
if(MPCGEN_AARCH64_CXX AND MPCGEN_QEMU_AARCH64)
  embed_cross(${embed_out}/embed_check_aarch64 ${MPCGEN_AARCH64_CXX} FLAGS ${embed_flags} -DEMBED_HOSTED -DEMBED_DOUBLE
              -DEMBED_STAGEWISE -DEMBED_FLOAT SOLVERS ${embed_solvers} SOURCES ${embed_dir}/embed_check.cpp LINK -lm)
  list(APPEND embed_images ${embed_out}/embed_check_aarch64)
  add_test(NAME embed.qemu_aarch64
           COMMAND ${MPCGEN_QEMU_AARCH64} -L /usr/aarch64-linux-gnu ${embed_out}/embed_check_aarch64)
  set_tests_properties(embed.qemu_aarch64 PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "\n50 passed, 0 failed"
                       FAIL_REGULAR_EXPRESSION "FAIL")
else()
  embed_missing_tool(embed.qemu_aarch64 "aarch64-linux-gnu-g++ / qemu-aarch64" "g++-aarch64-linux-gnu qemu-user")
endif()

# aarch64 Linux: the host solver suite (tests/solver/ solver_test: condensing, Jacobians, behaviour,
# the manifest footprint against sizeof(Workspace))
# cross-built with GoogleTest from Debian's source package (googletest, pulled in by libgtest-dev),
# one object per translation unit. Eigen and nlohmann-json are header-only: a folder of symlinks
# to them keeps the host's /usr/include (glibc, x86_64) off the cross compiler's include path.
# The JSON manifests are read from the source tree, which qemu-user sees.
set(MPCGEN_GTEST_SOURCE_DIR /usr/src/googletest/googletest CACHE PATH "GoogleTest sources for the aarch64 solver tests")
set(solver_src ${PROJECT_SOURCE_DIR}/tests/solver)
set(solver_tests condensing_test jacobian_test behaviour_test footprint_test solver_access dense_reference)  # and their references
# The solvers the suite includes: the generated headers named in variants.h.
file(STRINGS ${solver_src}/variants.h variant_includes REGEX "^#include \"[a-z0-9_]+\\.h\"")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${solver_src}/variants.h)
set(solver_variants "")
foreach(line IN LISTS variant_includes)
  string(REGEX REPLACE "^#include \"([a-z0-9_]+)\\.h\".*" "\\1" name "${line}")
  if(EXISTS ${MPCGEN_GENERATED_DIR}/${name}/${name}.cpp)
    list(APPEND solver_variants ${name})
  endif()
endforeach()
if(MPCGEN_AARCH64_CXX AND MPCGEN_QEMU_AARCH64 AND EXISTS ${MPCGEN_GTEST_SOURCE_DIR}/src/gtest-all.cc)
  set(st_dir ${embed_out}/solver_tests_aarch64)
  set(st_bin ${st_dir}/solver_test_aarch64)
  get_target_property(eigen_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  get_target_property(json_dirs nlohmann_json::nlohmann_json INTERFACE_INCLUDE_DIRECTORIES)
  list(GET eigen_dirs 0 eigen_dir)
  list(GET json_dirs 0 json_dir)
  file(MAKE_DIRECTORY ${st_dir}/include)
  file(CREATE_LINK ${eigen_dir}/Eigen ${st_dir}/include/Eigen SYMBOLIC)
  file(CREATE_LINK ${json_dir}/nlohmann ${st_dir}/include/nlohmann SYMBOLIC)

  set(st_flags -std=c++17 -O2 -DNDEBUG -pthread)
  set(st_gtest_includes -I${MPCGEN_GTEST_SOURCE_DIR}/include -I${MPCGEN_GTEST_SOURCE_DIR})
  set(st_variant_includes "")
  foreach(name IN LISTS solver_variants)
    list(APPEND st_variant_includes -I${MPCGEN_GENERATED_DIR}/${name})
  endforeach()
  # st_object(<object> <source> <flags...>): one translation unit, header dependencies from -MD.
  function(st_object object source)
    get_filename_component(object_name ${object} NAME)
    add_custom_command(OUTPUT ${object}
                       COMMAND ${MPCGEN_AARCH64_CXX} ${ARGN} -MD -MF ${object}.d -c ${source} -o ${object}
                       DEPENDS ${source} DEPFILE ${object}.d
                       COMMENT "Cross-compiling ${object_name} (aarch64)" VERBATIM)
  endfunction()
  set(st_objects "")
  foreach(unit gtest-all gtest_main)
    st_object(${st_dir}/${unit}.o ${MPCGEN_GTEST_SOURCE_DIR}/src/${unit}.cc ${st_flags} ${st_gtest_includes})
    list(APPEND st_objects ${st_dir}/${unit}.o)
  endforeach()
  foreach(name IN LISTS solver_variants)
    # The emitted code's contract, as on the host (cmake/generated_solvers.cmake).
    st_object(${st_dir}/${name}.o ${MPCGEN_GENERATED_DIR}/${name}/${name}.cpp ${st_flags}
              -Wall -Wextra -Werror -fno-exceptions -fno-rtti -I${MPCGEN_GENERATED_DIR}/${name})
    list(APPEND st_objects ${st_dir}/${name}.o)
  endforeach()
  # The test code at -O1, as on the host (tests/CMakeLists.txt); the solvers it calls keep -O2.
  foreach(unit IN LISTS solver_tests)
    st_object(${st_dir}/${unit}.o ${solver_src}/${unit}.cpp ${st_flags} -O1 -DGTEST_HAS_PTHREAD=1
              "-DMPCGEN_GENERATED_DIR=\"${MPCGEN_GENERATED_DIR}\"" ${st_variant_includes} -I${st_dir}/include
              ${st_gtest_includes})
    list(APPEND st_objects ${st_dir}/${unit}.o)
  endforeach()
  add_custom_command(OUTPUT ${st_bin}
                     COMMAND ${MPCGEN_AARCH64_CXX} -pthread ${st_objects} -lm -o ${st_bin}
                     DEPENDS ${st_objects} COMMENT "Linking solver_test_aarch64" VERBATIM)
  add_custom_target(embed_solver_tests_aarch64 ALL DEPENDS ${st_bin})
  add_test(NAME embed.qemu_aarch64_solver_tests COMMAND ${MPCGEN_QEMU_AARCH64} -L /usr/aarch64-linux-gnu ${st_bin})
  set_tests_properties(embed.qemu_aarch64_solver_tests PROPERTIES TIMEOUT 600 COST 35  # started early: ~35 s
                       PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] [0-9]+ tests?\\." FAIL_REGULAR_EXPRESSION "FAILED")
elseif(NOT (MPCGEN_AARCH64_CXX AND MPCGEN_QEMU_AARCH64))
  embed_missing_tool(embed.qemu_aarch64_solver_tests "aarch64-linux-gnu-g++ / qemu-aarch64" "g++-aarch64-linux-gnu qemu-user")
else()
  embed_missing_tool(embed.qemu_aarch64_solver_tests "${MPCGEN_GTEST_SOURCE_DIR}/src/gtest-all.cc" "googletest")
endif()

add_custom_target(embed_images ALL DEPENDS ${embed_images})

# The footprint table (docs/embedding.md): `cmake --build build --target embed_footprint`.
if(MPCGEN_ARM_CXX AND MPCGEN_QEMU_ARM)
  set(footprint_command ${CMAKE_COMMAND} -DSIZE=${MPCGEN_ARM_SIZE} -DNM=${MPCGEN_ARM_NM} -DQEMU=${MPCGEN_QEMU_ARM}
      -DDIR=${embed_out} -P ${CMAKE_CURRENT_SOURCE_DIR}/footprint.cmake)
  add_custom_target(embed_footprint COMMAND ${footprint_command} DEPENDS ${embed_images} VERBATIM)
  # The table, and exit 0 only while the float dyn_coupled_hp25 meets the embedding goal.
  add_exit_test(embed.footprint 0 "dyn_coupled_hp25_float" ${footprint_command})
  set_tests_properties(embed.footprint PROPERTIES TIMEOUT 120)
endif()
