blocksim_add_library(blocksim_diagrams
  SOURCES scorbot_plant.cc controller_params.cc controllers.cc measurement_chain.cc closed_loop.cc experiment.cc robot_experiment.cc plant_uncertainty.cc loop_analysis.cc
  PUBLIC_DEPS blocksim_blocks blocksim_multibody blocksim_framework)

# Robustness studies: the YAML study file and the SQLite results store (not part of the
# installed package, whose users need neither).
find_package(SQLite3 REQUIRED)
add_library(blocksim_study params_files.cc study.cc sqlite_file.cc study_database.cc tuning.cc tuning_database.cc)
target_link_libraries(blocksim_study PUBLIC blocksim_diagrams blocksim_yaml blocksim_tune PRIVATE SQLite::SQLite3 blocksim_warnings)
