blocksim_add_library(blocksim_blocks
  SOURCES primitives/csv_table.cc primitives/csv_trajectory.cc
  PUBLIC_DEPS blocksim_framework)
# fast-cpp-csv-parser's header trips GCC's string-truncation check when inlined.
set_source_files_properties(primitives/csv_table.cc PROPERTIES COMPILE_OPTIONS -Wno-stringop-truncation)
