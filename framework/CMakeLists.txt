find_package(Threads REQUIRED)
blocksim_add_library(blocksim_framework
  SOURCES context.cc diagram.cc diagram_builder.cc graphviz.cc integrator.cc leaf_system.cc log.cc
          program.cc simulator.cc system.cc analysis/monte_carlo.cc
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Boost::boost Threads::Threads)
