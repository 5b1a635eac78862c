find_package(benchmark REQUIRED)
add_executable(framework_bench framework_bench.cc)
target_link_libraries(framework_bench PRIVATE blocksim benchmark::benchmark blocksim_warnings)

# Includes simbody_model.h for the bare Simbody loop: C++17 and no NDEBUG, as in
# multibody/CMakeLists.txt.
find_package(Simbody REQUIRED)
add_executable(arm_bench arm_bench.cc)
target_link_libraries(arm_bench PRIVATE blocksim SimTKsimbody benchmark::benchmark blocksim_warnings)
set_target_properties(arm_bench PROPERTIES CXX_STANDARD 17)
target_compile_options(arm_bench PRIVATE -UNDEBUG)
target_include_directories(arm_bench SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})

# The hand-fused sine scenario: the speed yardstick and, in tests/, an independent
# implementation of the equations.
add_library(blocksim_fused_baseline STATIC fused_baseline.cc)
target_link_libraries(blocksim_fused_baseline PUBLIC blocksim PRIVATE blocksim_warnings)
add_executable(closed_loop_bench closed_loop_bench.cc)
target_link_libraries(closed_loop_bench PRIVATE blocksim_fused_baseline benchmark::benchmark blocksim_warnings)
# The same two runs alternated in one process (a timed program): a ratio less exposed to a noisy VM.
add_executable(closed_loop_pairs closed_loop_pairs.cc)
target_link_libraries(closed_loop_pairs PRIVATE blocksim_fused_baseline blocksim_warnings)

# RK4 against RK45 over the paper's runs (a timed program, not a Google Benchmark: each row is
# 20 closed-loop runs).
find_package(CLI11 REQUIRED)
add_executable(integrator_study integrator_study.cc)
target_link_libraries(integrator_study PRIVATE blocksim CLI11::CLI11 blocksim_warnings)
