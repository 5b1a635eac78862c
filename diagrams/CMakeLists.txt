blocksim_add_library(blocksim_diagrams
  SOURCES scorbot_plant.cc controller_params.cc controllers.cc measurement_chain.cc closed_loop.cc experiment.cc robot_experiment.cc
  PUBLIC_DEPS blocksim_blocks blocksim_multibody blocksim_framework)
