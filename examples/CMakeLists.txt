find_package(CLI11 REQUIRED)
add_executable(custom_diagram custom_diagram/custom_diagram.cc)
target_link_libraries(custom_diagram PRIVATE blocksim CLI11::CLI11 blocksim_warnings)
