blocksim_add_library(blocksim_blocks
  SOURCES primitives/csv_table.cc primitives/csv_trajectory.cc primitives/linear_system.cc
          primitives/transfer_function.cc primitives/pid_controller.cc
          actuators/dc_motor.cc actuators/deadzone.cc actuators/elastoplastic_friction.cc
          control/dsc_filter.cc control/fuzzy_system.cc control/projection_adaptation.cc
          control/friction_observer.cc control/dsc_step1.cc control/dsc_step2.cc
          control/deadzone_inverse.cc control/sliding_surface.cc control/dsc_control_law.cc control/nominal_mass_matrix.cc
          trajectories/sine_trajectory.cc trajectories/circle_trajectory.cc
          trajectories/csv_joint_trajectory.cc trajectories/waypoint_trajectory.cc
  PUBLIC_DEPS blocksim_multibody blocksim_framework)
# fast-cpp-csv-parser's header trips GCC's string-truncation check when inlined.
set_source_files_properties(primitives/csv_table.cc PROPERTIES COMPILE_OPTIONS -Wno-stringop-truncation)
