find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
# The programs' toolkit (common/): the command line, number and file output, gnuplot and dot,
# progress, and the single-scenario main; every program links it.
add_library(blocksim_example_common STATIC common/scenario_main.cc common/text_output.cc
            common/external_tools.cc common/progress.cc)
target_link_libraries(blocksim_example_common PUBLIC blocksim CLI11::CLI11 PRIVATE blocksim_warnings)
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
add_executable(urdf_info urdf_info/urdf_info.cc)
target_link_libraries(urdf_info PRIVATE blocksim_example_common blocksim_warnings)
add_executable(urdf_tracking urdf_tracking/urdf_tracking.cc)
target_link_libraries(urdf_tracking PRIVATE blocksim_example_common blocksim_study blocksim_warnings)

# Robustness studies: threads always; MPI ranks where MPI is found (BLOCKSIM_WITH_MPI).
if(BLOCKSIM_WITH_MPI_WANTED)
  find_package(MPI QUIET COMPONENTS CXX)
  blocksim_resolve_optional_part(BLOCKSIM_WITH_MPI "${MPI_CXX_FOUND}" "robustness_study's MPI ranks"
                                 "libopenmpi-dev openmpi-bin")
endif()
add_executable(robustness_study robustness_study/robustness_study.cc robustness_study/study_runner.cc)
target_link_libraries(robustness_study PRIVATE blocksim_example_common blocksim_study Threads::Threads blocksim_warnings)
target_include_directories(robustness_study PRIVATE ${PROJECT_SOURCE_DIR})
if(BLOCKSIM_WITH_MPI_ENABLED)
  target_sources(robustness_study PRIVATE robustness_study/study_mpi.cc)
  target_compile_definitions(robustness_study PRIVATE BLOCKSIM_HAVE_MPI)
  target_link_libraries(robustness_study PRIVATE MPI::MPI_CXX)
endif()
