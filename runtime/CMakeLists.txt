# Closed-loop simulator harness (issue 3): plants, roads, speed profiles, waypoint search,
# references, PI, the generated-solver adapter, the closed loop with its indicators, and mpcsim.

add_library(mpcgen_sim STATIC
  src/control/closed_loop.cpp
  src/control/name_binding.cpp
  src/control/pi_speed_controller.cpp
  src/control/variant_registry.cpp
  src/reference/reference_builder.cpp
  src/reference/speed_profile.cpp
  src/reference/waypoint_finder.cpp
  src/report/indicators.cpp
  src/report/line_plot.cpp
  src/report/plot_file.cpp
  src/report/run_log_csv.cpp
  src/report/run_plots.cpp
  src/road/centre_line_csv.cpp
  src/road/curvature.cpp
  src/road/path.cpp
  src/road/smoothing_spline.cpp
  src/road/thesis_corner.cpp
  src/road/track.cpp
  src/thesis/robustness_sweep.cpp
  src/thesis/thesis_conclusions.cpp
  src/thesis/thesis_report.cpp
  src/thesis/thesis_sensitivity.cpp
  src/thesis/thesis_runs.cpp
  src/vehicle/plant.cpp
  src/vehicle/tyre_model.cpp
  src/vehicle/vehicle_file.cpp
)
find_package(Threads REQUIRED)
target_include_directories(mpcgen_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcgen_sim PUBLIC Threads::Threads)  # the robustness sweep runs its closed loops in parallel
# GSL's B-splines for the centre-line smoothing spline, Eigen's sparse Cholesky for its normal
# equations, yaml-cpp for vehicle files.
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)  # the plots: PNG, SVG, PDF surfaces and text
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()
target_link_libraries(mpcgen_sim PRIVATE PkgConfig::GSL PkgConfig::CAIRO Eigen3::Eigen yaml-cpp)
target_compile_features(mpcgen_sim PUBLIC cxx_std_17)
target_compile_options(mpcgen_sim PRIVATE -Wall -Wextra)

# Generated solvers the harness drives, one name per line: adding a variant is adding its name.
# A name whose CMake target mpcgen_solver_<name> is not defined in this build is skipped (its
# header is not on the include path, so __has_include leaves it out of the registry).
set(MPCGEN_SIM_VARIANTS
  kin_lat_hp10
  kin_lat_hp25
  kin_lat_hp30
  kin_coupled_hp25
  dyn_lat_hp25
  dyn_coupled_hp25
  kin_lat_robust
  kin_coupled_robust
  dyn_lat_robust
  dyn_coupled_robust
  kin_lat_hp25_riccati
  kin_lat_robust_riccati
  kin_lat_hp10_free
  kin_lat_hp25_free
  kin_lat_hp30_free
  kin_coupled_hp25_free
  dyn_lat_hp25_free
  dyn_coupled_hp25_free
  dyn_coupled_hp25_row_soft
  dyn_coupled_hp25_runtime
  kin_lat_hp25_runtime
  dyn_lat_hp25_runtime
  dyn_coupled_hp25_shifted
)
# Registered too, but not part of the thesis study (`mpcsim --robustness` leaves them out): a
# longer horizon, the 1:10 car.
set(MPCGEN_SIM_OTHER_VARIANTS
  dyn_coupled_hp100_ipm
  kin_lat_f1tenth
  dyn_coupled_f1tenth
)

# The thesis's controllers made for a second car, the `bmw320i` vehicle preset (CommonRoad
# vehicle 2, runtime/src/vehicle/vehicle_file.cpp), which `mpcsim --thesis --sensitivity` drives
# as its "car" assumption: written at build time from examples/thesis/ with the car's constants
# (cornering stiffness to seven digits of the preset's 1.048 * 20.89 per newton of axle load).
set(MPCGEN_SECOND_CAR_KINEMATIC L "2.578 m")
set(MPCGEN_SECOND_CAR_DYNAMIC m "1093.3 kg" Iz "1791.6 kg*m^2" lf "1.156 m" lr "1.422 m"
    Cf "129516.4 N/rad" Cr "105289.0 N/rad")
foreach(thesis_variant kin_lat_hp10 kin_lat_hp25 kin_lat_hp30 kin_coupled_hp25 dyn_lat_hp25 dyn_coupled_hp25)
  set(name ${thesis_variant}_bmw320i)
  if(thesis_variant MATCHES "^kin_")
    set(constants ${MPCGEN_SECOND_CAR_KINEMATIC})
  else()
    set(constants ${MPCGEN_SECOND_CAR_DYNAMIC})
  endif()
  mpcgen_description_variant(${CMAKE_CURRENT_BINARY_DIR}/second_car/${name}.yaml
                             FROM ${PROJECT_SOURCE_DIR}/examples/thesis/${thesis_variant}.yaml NAME ${name}
                             CONSTANTS ${constants})
  mpcgen_add_solver(mpcgen_solver_${name} DESCRIPTION ${CMAKE_CURRENT_BINARY_DIR}/second_car/${name}.yaml)
  target_compile_options(mpcgen_solver_${name} PRIVATE -Wall -Wextra -Werror -fno-exceptions -fno-rtti)
  list(APPEND MPCGEN_SIM_OTHER_VARIANTS ${name})
endforeach()

set(MPCGEN_SIM_VARIANT_INCLUDES "")
set(MPCGEN_SIM_VARIANT_REGISTRATIONS "")
foreach(variant IN LISTS MPCGEN_SIM_VARIANTS MPCGEN_SIM_OTHER_VARIANTS)
  set(thesis_study true)
  if(variant IN_LIST MPCGEN_SIM_OTHER_VARIANTS)
    set(thesis_study false)
  endif()
  string(APPEND MPCGEN_SIM_VARIANT_INCLUDES
    "#if __has_include(\"${variant}.h\")\n#include \"${variant}.h\"\n#define MPCGEN_SIM_HAS_${variant} 1\n#endif\n")
  string(APPEND MPCGEN_SIM_VARIANT_REGISTRATIONS
    "#ifdef MPCGEN_SIM_HAS_${variant}\n  registry.add_generated<${variant}::Traits>(\"${variant}\", ${thesis_study});\n#endif\n")
endforeach()
configure_file(variants/registered_variants.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/registered_variants.cpp @ONLY)

add_library(mpcgen_sim_variants STATIC ${CMAKE_CURRENT_BINARY_DIR}/registered_variants.cpp)
target_link_libraries(mpcgen_sim_variants PUBLIC mpcgen_sim)
foreach(variant IN LISTS MPCGEN_SIM_VARIANTS MPCGEN_SIM_OTHER_VARIANTS)
  # The solver targets are defined before this directory (cmake/generated_solvers.cmake); linking
  # them by name also orders their build before everything that links the registry.
  if(TARGET mpcgen_solver_${variant})
    target_link_libraries(mpcgen_sim_variants PRIVATE mpcgen_solver_${variant})
  endif()
endforeach()

# Sweeps (docs/simulator.md "Sweeps"): specs, jobs, GNU parallel / Slurm scripts, merge.
add_library(mpcgen_sweep STATIC
  src/sweep/sweep_job.cpp
  src/sweep/sweep_merge.cpp
  src/sweep/sweep_plot.cpp
  src/sweep/sweep_scripts.cpp
  src/sweep/spec_yaml.cpp
  src/sweep/sweep_spec.cpp
)
target_link_libraries(mpcgen_sweep PUBLIC mpcgen_sim PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
target_compile_options(mpcgen_sweep PRIVATE -Wall -Wextra)

# Closed-loop tuning (docs/simulator.md "Tuning"): weights files, tuning specs, NLopt's search.
find_package(NLopt CONFIG REQUIRED)
add_library(mpcgen_tune STATIC
  src/tune/tuner.cpp
  src/tune/tune_spec.cpp
  src/tune/thesis_retune.cpp
  src/tune/weights_file.cpp
)
target_link_libraries(mpcgen_tune PUBLIC mpcgen_sweep PRIVATE yaml-cpp NLopt::nlopt)
target_compile_options(mpcgen_tune PRIVATE -Wall -Wextra)

add_executable(mpcsim cli/mpcsim.cpp cli/sweep_commands.cpp cli/tune_command.cpp)
target_link_libraries(mpcsim PRIVATE mpcgen_sim_variants mpcgen_tune CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(mpcsim PRIVATE -Wall -Wextra)
target_compile_definitions(mpcsim PRIVATE MPCGEN_RETUNED_WEIGHTS_DIR="${PROJECT_SOURCE_DIR}/runtime/thesis/retuned")
if(MPCGEN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
