# The libFuzzer targets, built on their own with clang (scripts/test.sh fuzz):
#   CXX=clang++ cmake -S tests/fuzz -B build-fuzz && cmake --build build-fuzz
#   csv_fuzzer   the CSV reader (seeds: tests/fuzz/corpus)
#   urdf_fuzzer  the URDF loader (seeds: models/*.urdf)
#   study_fuzzer the study file loader (seeds: studies/*.yaml); it links the library, built
#                here with clang and coverage instrumentation (no tests, examples or benchmarks)
cmake_minimum_required(VERSION 3.22)
project(blocksim_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
# libFuzzer is clang's: with another compiler, or without clang's runtime, say which packages.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
check_cxx_source_compiles("#include <cstddef>
#include <cstdint>
extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }" BLOCKSIM_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT BLOCKSIM_HAVE_LIBFUZZER)
  message(FATAL_ERROR "the fuzz targets need clang's libFuzzer (${CMAKE_CXX_COMPILER_ID} cannot link "
                      "-fsanitize=fuzzer): apt-get install clang libclang-rt-14-dev, and configure with "
                      "CXX=clang++")
endif()
find_package(Threads REQUIRED)
set(fuzz_flags -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

add_executable(csv_fuzzer csv_fuzzer.cc ${root}/blocks/primitives/csv_table.cc)
target_include_directories(csv_fuzzer PRIVATE ${root})
target_compile_options(csv_fuzzer PRIVATE ${fuzz_flags})
target_link_options(csv_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(csv_fuzzer PRIVATE Threads::Threads)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
add_executable(urdf_fuzzer urdf_fuzzer.cc ${root}/multibody/urdf_loader.cc ${root}/multibody/robot_description.cc)
target_include_directories(urdf_fuzzer PRIVATE ${root})
target_compile_options(urdf_fuzzer PRIVATE ${fuzz_flags})
target_link_options(urdf_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(urdf_fuzzer PRIVATE Eigen3::Eigen urdfdom::urdfdom_model console_bridge::console_bridge tinyxml
                      Threads::Threads)

# The study loader needs the scenarios, variants and plant parameters: the library itself.
set(BLOCKSIM_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(BLOCKSIM_BUILD_EXAMPLES OFF CACHE BOOL "" FORCE)
set(BLOCKSIM_BUILD_BENCH OFF CACHE BOOL "" FORCE)
set(BLOCKSIM_BUILD_PYTHON OFF CACHE BOOL "" FORCE)
set(BLOCKSIM_SANITIZE "address,undefined" CACHE STRING "" FORCE)
add_compile_options(-fsanitize=fuzzer-no-link)
add_subdirectory(${root} blocksim)
add_executable(study_fuzzer study_fuzzer.cc)
target_compile_options(study_fuzzer PRIVATE ${fuzz_flags})
target_link_options(study_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(study_fuzzer PRIVATE blocksim_study)
