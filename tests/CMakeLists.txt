find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(SQLite3 REQUIRED)
include(GoogleTest)

# blocksim_add_test(NAME SOURCES ... LIBS ...): one GoogleTest binary per folder of the plan.
function(blocksim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main blocksim_warnings)
  target_compile_definitions(${name} PRIVATE BLOCKSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  # Listed when ctest runs, not at build time: a sanitized binary under load can be slow to list.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

blocksim_add_test(framework_tests
  SOURCES framework/builder_test.cc framework/integrator_test.cc framework/simulator_test.cc framework/simulator_bounds_test.cc
          framework/allocation_test.cc framework/cache_entry_test.cc analysis/monte_carlo_test.cc analysis/linearize_test.cc analysis/differences_test.cc analysis/periodic_start_test.cc analysis/failure_bound_test.cc analysis/loop_margins_test.cc
  LIBS blocksim LABELS unit)
blocksim_add_test(tune_tests SOURCES analysis/tune_test.cc LIBS blocksim blocksim_tune LABELS unit)
target_link_libraries(tune_tests PRIVATE GTest::gmock)
blocksim_add_test(primitives_tests
  SOURCES primitives/primitives_test.cc primitives/csv_test.cc primitives/library_test.cc primitives/random_test.cc
  LIBS blocksim LABELS unit)

# An outside project finds the installed package with find_package(blocksim).
add_test(NAME install_and_find_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
set_tests_properties(install_and_find_package PROPERTIES LABELS "install" TIMEOUT 600)
blocksim_add_test(multibody_tests SOURCES multibody/arm_test.cc multibody/urdf_test.cc multibody/urdf_errors_test.cc multibody/featherstone_test.cc
  LIBS blocksim LABELS unit)
target_compile_definitions(multibody_tests PRIVATE BLOCKSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
blocksim_add_test(actuators_tests SOURCES actuators/actuators_test.cc LIBS blocksim LABELS unit)
blocksim_add_test(diagrams_tests SOURCES diagrams/plant_test.cc LIBS blocksim LABELS unit)
blocksim_add_test(control_tests SOURCES control/control_blocks_test.cc LIBS blocksim LABELS unit)
target_sources(control_tests PRIVATE control/dsc_laws_test.cc control/trajectory_test.cc)
target_sources(diagrams_tests PRIVATE diagrams/controllers_test.cc)

# The paper reproduction's physics: one process, so the 35 runs are made once.
add_executable(paper_regression_tests regression/paper_regression_test.cc)
target_link_libraries(paper_regression_tests PRIVATE blocksim GTest::gtest GTest::gtest_main
                      Threads::Threads blocksim_warnings)
add_test(NAME paper_regression COMMAND paper_regression_tests)
set_tests_properties(paper_regression PROPERTIES LABELS "regression" TIMEOUT 1800)
# Each of its code paths once and short: the sanitizer stage's stand-in for it (docs/testing.md).
add_executable(paper_paths_tests regression/paper_paths_test.cc)
target_link_libraries(paper_paths_tests PRIVATE blocksim GTest::gtest GTest::gtest_main
                      Threads::Threads blocksim_warnings)
add_test(NAME paper_paths COMMAND paper_paths_tests)
set_tests_properties(paper_paths PROPERTIES LABELS "paths" TIMEOUT 900)

add_test(NAME reproduce_paper_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/reproduce_paper_cli.sh
                                          $<TARGET_FILE:reproduce_paper>)
set_tests_properties(reproduce_paper_cli PROPERTIES LABELS "examples" TIMEOUT 300)
blocksim_add_test(bench_tests SOURCES bench/fused_baseline_test.cc LIBS blocksim_fused_baseline LABELS unit)
target_sources(diagrams_tests PRIVATE diagrams/reference_test.cc diagrams/determinism_test.cc diagrams/robot_test.cc
                                     diagrams/sensors_test.cc diagrams/study_test.cc diagrams/params_file_test.cc
                                     diagrams/loop_analysis_test.cc diagrams/tuning_test.cc)
target_link_libraries(diagrams_tests PRIVATE blocksim_study SQLite::SQLite3)
target_compile_definitions(diagrams_tests PRIVATE BLOCKSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# Soak: labelled so it can be run apart (ctest -L soak), and run in CI.
add_executable(soak_tests regression/soak_test.cc)
target_link_libraries(soak_tests PRIVATE blocksim GTest::gtest GTest::gtest_main blocksim_warnings)
add_test(NAME soak COMMAND soak_tests)
set_tests_properties(soak PROPERTIES LABELS "soak" TIMEOUT 1800)
add_test(NAME urdf_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/urdf_cli.sh $<TARGET_FILE:urdf_info>
                                   $<TARGET_FILE:urdf_tracking> ${PROJECT_SOURCE_DIR}/models)
set_tests_properties(urdf_cli PROPERTIES LABELS "examples" TIMEOUT 300)
blocksim_add_test(ranks_tests SOURCES examples/ranks_test.cc LIBS blocksim_ranks LABELS unit)
add_test(NAME robustness_study_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/robustness_study_cli.sh
                                               $<TARGET_FILE:robustness_study>)
set_tests_properties(robustness_study_cli PROPERTIES LABELS "examples" TIMEOUT 600)
add_test(NAME tune_gains_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/tune_gains_cli.sh
                                          $<TARGET_FILE:tune_gains>)
set_tests_properties(tune_gains_cli PROPERTIES LABELS "examples" TIMEOUT 900)
add_test(NAME loop_analysis_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/loop_analysis_cli.sh
                                             $<TARGET_FILE:loop_analysis>)
set_tests_properties(loop_analysis_cli PROPERTIES LABELS "examples" TIMEOUT 300)
add_test(NAME exit_codes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/exit_codes.sh
         $<TARGET_FILE:reproduce_paper> $<TARGET_FILE:urdf_info> $<TARGET_FILE:urdf_tracking>
         $<TARGET_FILE:robustness_study> $<TARGET_FILE:sine_tracking> $<TARGET_FILE:circle_tracking>
         $<TARGET_FILE:disturbance_rejection> $<TARGET_FILE:custom_diagram> $<TARGET_FILE:open_loop_plant>
         $<TARGET_FILE:loop_analysis>)
set_tests_properties(exit_codes PROPERTIES LABELS "examples" TIMEOUT 120)

# The long tests start first (ctest -j runs the highest COST first; a clean build folder has no
# timings of its own yet): their seconds on this machine kind, in the sanitizer build where they
# run there too (the CLI tests are its longest), else in Release.
set_tests_properties(paper_regression PROPERTIES COST 70)
set_tests_properties(robustness_study_cli PROPERTIES COST 16)
set_tests_properties(tune_gains_cli PROPERTIES COST 21)
set_tests_properties(loop_analysis_cli PROPERTIES COST 17)
set_tests_properties(urdf_cli PROPERTIES COST 13)
set_tests_properties(reproduce_paper_cli PROPERTIES COST 8)
set_tests_properties(paper_paths PROPERTIES COST 8)
set_tests_properties(install_and_find_package soak PROPERTIES COST 6)
