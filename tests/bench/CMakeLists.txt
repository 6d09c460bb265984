# Tests of the bench tool (runtime/bench): the QP file format (docs/qp-format.md), dump -> reload
# round trips through the generated solvers, and mpcbench's --dump-qp / --solve-qp end to end.
# test_nmpc: the NMPC reference (Ipopt, runtime/bench/nmpc_solver.h) against the LTV solver.
# Needs the mpcgen_bench library and the mpcbench executable (runtime/bench); never asserts timing.
if(NOT TARGET mpcgen_bench)
  return()
endif()
add_executable(mpcbench_tests test_qp_file.cpp test_qp_roundtrip.cpp test_mpcbench_cli.cpp test_nmpc.cpp test_stress.cpp
                              test_horizon_sweep.cpp test_axis_methods.cpp test_retime.cpp)
target_link_libraries(mpcbench_tests PRIVATE mpcgen_bench nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(mpcbench_tests PRIVATE MPCBENCH_EXE="$<TARGET_FILE:mpcbench>")
target_compile_options(mpcbench_tests PRIVATE -Wall -Wextra)
add_dependencies(mpcbench_tests mpcbench)
gtest_discover_tests(mpcbench_tests DISCOVERY_TIMEOUT 60)

# The QP stress test (docs/stress.md) at a CI-sized N over every solver of the build, the float
# ones included: fails on any wrong "optimal" or "infeasible" (mpcbench exits 1), prints the table
# of counts either way.
add_test(NAME mpcbench.Stress COMMAND mpcbench --stress 3000 --seed 11)
set_tests_properties(mpcbench.Stress PROPERTIES TIMEOUT 600)

# runtime/bench/side_by_side.py and compare_code.py, each run with its exit status (0; 2: usage,
# 1: a run that failed) and output (add_exit_test, tests/CMakeLists.txt).
function(bench_script_expect name script exit match)
  add_exit_test(mpcbench.${name} ${exit} "${match}" ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/runtime/bench/${script} ${ARGN})
endfunction()
# side_by_side.py end to end, one build against itself (one alternating round on a shortened
# closed loop): the table, its three phases and both ratio columns are printed.
bench_script_expect(SideBySideTable side_by_side.py 0
                    "\\| kin_lat_hp10 \\| condense \\| [0-9.e+]+ \\| [0-9.e+]+ \\| [0-9.]+ \\| [0-9.]+ \\|.*\\| kin_lat_hp10 \\| step warm \\| [0-9.e+]+ \\| [0-9.e+]+ \\| [0-9.]+ \\| [0-9.]+ \\|"
                    --baseline $<TARGET_FILE:mpcbench> --candidate $<TARGET_FILE:mpcbench> --rounds 1 --
                    --variant kin_lat_hp10 --max-time 2 --no-ipopt --no-footprint)
# --statistic p99 compares each run's p99 instead, and says so.
bench_script_expect(SideBySideP99 side_by_side.py 0
                    "p99s over each run's QPs, in µs.*\\| kin_lat_hp10 \\| step warm \\| [0-9.e+]+ \\| [0-9.e+]+ \\| [0-9.]+ \\|"
                    --statistic p99 --baseline $<TARGET_FILE:mpcbench> --candidate $<TARGET_FILE:mpcbench> --rounds 1 --
                    --variant kin_lat_hp10 --max-time 2 --no-ipopt --no-footprint)
set(fake_report ${CMAKE_CURRENT_SOURCE_DIR}/fake_mpcbench_report.py)
bench_script_expect(SideBySideRejectsAMissingBinary side_by_side.py 2
                    "--baseline [^ ]*no-such-mpcbench: not an executable file"
                    --baseline ${CMAKE_CURRENT_BINARY_DIR}/no-such-mpcbench --candidate $<TARGET_FILE:mpcbench>)
bench_script_expect(SideBySideRejectsZeroRounds side_by_side.py 2 "--rounds 0: expected a whole number >= 1"
                    --baseline $<TARGET_FILE:mpcbench> --candidate $<TARGET_FILE:mpcbench> --rounds 0)
# A candidate whose report shares no variant with the baseline's: an error, not an empty table.
bench_script_expect(SideBySideRejectsBuildsWithoutACommonVariant side_by_side.py 1
                    "no variant in common \\(baseline: kin_lat_hp10; candidate: none\\)"
                    --baseline $<TARGET_FILE:mpcbench> --candidate ${fake_report} --rounds 1 --
                    --variant kin_lat_hp10 --max-time 1 --no-ipopt --no-footprint)

# runtime/bench/compare_code.py on one build against itself: every function of one solver's QP
# compared, none differs; a missing binary is named. (Not in the sanitizer build: the script runs
# uninstrumented, and objdump of an instrumented mpcbench takes 17 times as long.)
if(NOT MPCGEN_SANITIZE)
bench_script_expect(CompareCodeOfOneBuildFindsNoDifference compare_code.py 0
                    "^[1-9][0-9]* functions compared, 0 differ, 0 only in the baseline"
                    --baseline $<TARGET_FILE:mpcbench> --candidate $<TARGET_FILE:mpcbench>
                    --match "kin_lat_hp10::qp::QpDualActiveSet<")
bench_script_expect(CompareCodeRejectsAMissingBinary compare_code.py 2
                    "--baseline [^ ]*no-such-mpcbench: not an executable file"
                    --baseline ${CMAKE_CURRENT_BINARY_DIR}/no-such-mpcbench --candidate $<TARGET_FILE:mpcbench> --match x)
# A --match that names no function (a typo) is an error, not "0 functions compared".
bench_script_expect(CompareCodeRejectsAMatchOfNoFunction compare_code.py 2
                    "no function of [^ ]*mpcbench has 'no_such_solver::' in its name"
                    --baseline $<TARGET_FILE:mpcbench> --candidate $<TARGET_FILE:mpcbench> --match no_such_solver::)
bench_script_expect(CompareCodeRejectsAnEmptyMatch compare_code.py 2 "--match '': expected part of a function name"
                    --baseline $<TARGET_FILE:mpcbench> --candidate $<TARGET_FILE:mpcbench> --match=)
# An executable that is no object file: nm's message, no traceback.
bench_script_expect(CompareCodeNamesAFileNmCannotRead compare_code.py 2
                    "nm failed on [^ ]*fake_mpcbench_report.py \\(exit 1\\):.*file format not recognized"
                    --baseline ${fake_report} --candidate $<TARGET_FILE:mpcbench> --match x)
endif()

# mpcnmpc's command line: every value is checked before the first run (the runs take minutes, and
# Ipopt keeps its default for a value outside its range).
if(TARGET mpcnmpc)
  function(mpcnmpc_expect name match)
    add_exit_test(mpcnmpc.${name} 1 "${match}" $<TARGET_FILE:mpcnmpc> ${ARGN})
  endfunction()
  mpcnmpc_expect(NanMaxTimeIsRejected "--max-time: 'nan' is not a finite number" --max-time nan)
  mpcnmpc_expect(UnknownRunIsRejectedBeforeTheFirst "--runs: 9.9.9 not in \\{7.1.2,7.1.3,7.1.5,7.2.2,7.2.4\\}"
                 --runs 7.1.2,9.9.9)
  mpcnmpc_expect(ZeroToleranceIsRejected "--tol: '0' is outside \\(0, 1\\]" --tol 0)
  mpcnmpc_expect(PrintLevelOutsideIpoptsRangeIsRejected "--print-level: Value 13 not in range 0 to 12" --print-level 13)
  mpcnmpc_expect(NegativeIterationLimitIsRejected "--max-iter: Value -1 not in range" --max-iter -1)
endif()
