# The CSV reader's libFuzzer target, built on its own with clang (scripts/test.sh fuzz):
#   CXX=clang++ cmake -S tests/fuzz -B build-fuzz && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.22)
project(blocksim_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_executable(csv_fuzzer csv_fuzzer.cc ${root}/blocks/primitives/csv_table.cc)
target_include_directories(csv_fuzzer PRIVATE ${root})
target_compile_options(csv_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(csv_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
find_package(Threads REQUIRED)
target_link_libraries(csv_fuzzer PRIVATE Threads::Threads)
