add_executable(framework_bench framework_bench.cc)
target_link_libraries(framework_bench PRIVATE blocksim benchmark::benchmark blocksim_warnings)

# The bare Simbody loop includes simbody_model.h: compiled as multibody/CMakeLists.txt compiles
# Simbody's users (C++17, no NDEBUG), in its own source that includes no framework header.
find_package(Simbody REQUIRED)
add_library(blocksim_bare_simbody_bench OBJECT bare_simbody_bench.cc)
set_target_properties(blocksim_bare_simbody_bench PROPERTIES CXX_STANDARD 17)
target_compile_options(blocksim_bare_simbody_bench PRIVATE -UNDEBUG)
target_include_directories(blocksim_bare_simbody_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(blocksim_bare_simbody_bench SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(blocksim_bare_simbody_bench PRIVATE benchmark::benchmark blocksim_warnings)
add_executable(arm_bench arm_bench.cc serial_chain.cc $<TARGET_OBJECTS:blocksim_bare_simbody_bench>)
target_link_libraries(arm_bench PRIVATE blocksim SimTKsimbody benchmark::benchmark blocksim_warnings)

# The hand-fused sine scenario (blocksim_fused_baseline, defined beside tests/ in the top level).
add_executable(closed_loop_bench closed_loop_bench.cc)
target_link_libraries(closed_loop_bench PRIVATE blocksim_fused_baseline benchmark::benchmark blocksim_warnings)
# The same two runs alternated in one process (a timed program): a ratio less exposed to a noisy VM.
add_executable(closed_loop_pairs closed_loop_pairs.cc)
target_link_libraries(closed_loop_pairs PRIVATE blocksim_fused_baseline blocksim_warnings)

# Whole runs on robots from URDF files on each engine, and a study's rate (a timed program).
add_executable(robot_runs robot_runs.cc serial_chain.cc)
target_link_libraries(robot_runs PRIVATE blocksim blocksim_study blocksim_warnings)
target_compile_definitions(robot_runs PRIVATE BLOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# RK4 against RK45 over the paper's runs (a timed program, not a Google Benchmark: each row is
# 20 closed-loop runs). Its command line is the programs' (examples/common).
if(TARGET blocksim_example_common)
  add_executable(integrator_study integrator_study.cc)
  target_link_libraries(integrator_study PRIVATE blocksim_example_common blocksim_warnings)
endif()
