blocksim_add_library(blocksim_diagrams
  SOURCES scorbot_plant.cc
  PUBLIC_DEPS blocksim_blocks blocksim_multibody blocksim_framework)
