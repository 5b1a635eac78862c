blocksim_add_library(blocksim_blocks
  SOURCES primitives/csv_table.cc primitives/csv_trajectory.cc
          actuators/dc_motor.cc actuators/deadzone.cc actuators/elastoplastic_friction.cc
  PUBLIC_DEPS blocksim_multibody blocksim_framework)
# fast-cpp-csv-parser's header trips GCC's string-truncation check when inlined.
set_source_files_properties(primitives/csv_table.cc PROPERTIES COMPILE_OPTIONS -Wno-stringop-truncation)
