find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
# The programs' toolkit (common/): the command line, number and file output, gnuplot and dot,
# progress, the interrupt notice, and the single-scenario main; every program links it.
# CLI11 is seen by command_line.cc alone: its templates are compiled once here, not per program.
add_library(blocksim_example_common STATIC common/command_line.cc common/scenario_main.cc
            common/text_output.cc common/external_tools.cc common/progress.cc common/interrupt.cc)
target_link_libraries(blocksim_example_common PUBLIC blocksim PRIVATE CLI11::CLI11 blocksim_warnings)
target_include_directories(blocksim_example_common PUBLIC ${PROJECT_SOURCE_DIR})
add_executable(custom_diagram custom_diagram/custom_diagram.cc)
target_link_libraries(custom_diagram PRIVATE blocksim_example_common blocksim_warnings)
add_executable(open_loop_plant open_loop_plant/open_loop_plant.cc)
target_link_libraries(open_loop_plant PRIVATE blocksim_example_common blocksim_warnings)
foreach(example sine_tracking circle_tracking disturbance_rejection)
  add_executable(${example} ${example}/${example}.cc)
  target_link_libraries(${example} PRIVATE blocksim_example_common blocksim_warnings)
endforeach()
add_executable(reproduce_paper reproduce_paper/reproduce_paper.cc reproduce_paper/paper_runs.cc
               reproduce_paper/paper_report.cc reproduce_paper/paper_figures.cc)
target_link_libraries(reproduce_paper PRIVATE blocksim_example_common blocksim_study Threads::Threads blocksim_warnings)
add_executable(loop_analysis loop_analysis/loop_analysis.cc loop_analysis/loop_report.cc)
target_link_libraries(loop_analysis PRIVATE blocksim_example_common blocksim_study Threads::Threads blocksim_warnings)
add_executable(urdf_info urdf_info/urdf_info.cc)
target_link_libraries(urdf_info PRIVATE blocksim_example_common blocksim_warnings)
add_executable(urdf_tracking urdf_tracking/urdf_tracking.cc)
target_link_libraries(urdf_tracking PRIVATE blocksim_example_common blocksim_study blocksim_warnings)

# Work on MPI ranks (common/ranks.h) for robustness studies and tunings: one process of threads
# always; MPI ranks where MPI is found (BLOCKSIM_WITH_MPI).
if(BLOCKSIM_WITH_MPI_WANTED)
  find_package(MPI QUIET COMPONENTS CXX)
  blocksim_resolve_optional_part(BLOCKSIM_WITH_MPI "${MPI_CXX_FOUND}" "MPI ranks for studies and tunings"
                                 "libopenmpi-dev openmpi-bin")
endif()
add_library(blocksim_ranks STATIC common/ranks.cc)
target_include_directories(blocksim_ranks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blocksim_ranks PRIVATE blocksim_warnings)
if(BLOCKSIM_WITH_MPI_ENABLED)
  target_compile_definitions(blocksim_ranks PRIVATE BLOCKSIM_HAVE_MPI)
  target_link_libraries(blocksim_ranks PUBLIC MPI::MPI_CXX)
endif()
add_executable(robustness_study robustness_study/robustness_study.cc robustness_study/study_runner.cc)
target_link_libraries(robustness_study PRIVATE blocksim_example_common blocksim_study blocksim_ranks
                      Threads::Threads blocksim_warnings)
add_executable(tune_gains tune_gains/tune_gains.cc tune_gains/tuning_ranks.cc)
target_link_libraries(tune_gains PRIVATE blocksim_example_common blocksim_study blocksim_ranks
                      Threads::Threads blocksim_warnings)
