find_package(Threads REQUIRED)
blocksim_add_library(blocksim_framework
  SOURCES context.cc diagram.cc diagram_builder.cc graphviz.cc integrator.cc leaf_system.cc log.cc
          program.cc simulator.cc system.cc analysis/job_pool.cc analysis/monte_carlo.cc
          analysis/linearize.cc analysis/differences.cc analysis/periodic_start.cc analysis/loop_margins.cc
          analysis/failure_bound.cc
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Boost::boost Threads::Threads)

# YAML reading and writing of parameter structs (yaml_fields.h): for the programs, the study and
# the Python package; not part of the installed package, whose users need no yaml-cpp.
find_package(yaml-cpp REQUIRED)
add_library(blocksim_yaml yaml_fields.cc)
target_link_libraries(blocksim_yaml PUBLIC blocksim_framework yaml-cpp PRIVATE blocksim_warnings)

# Tuning (analysis/tune.h) searches with NLopt: for the programs, the study and the Python
# package; not part of the installed package, whose users need no NLopt.
find_package(NLopt REQUIRED)
add_library(blocksim_tune analysis/tune.cc)
target_link_libraries(blocksim_tune PUBLIC blocksim_framework PRIVATE NLopt::nlopt blocksim_warnings)
