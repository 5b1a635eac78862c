cmake_minimum_required(VERSION 3.22)
project(blocksim VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Unity builds: each target's sources compiled a few at a time as one unit, which halves the
# build (Eigen's and the standard headers parsed, and their templates instantiated, once per
# unit instead of once per file) and gives the same code (bench/ and the paper's table checked
# it). A helper in an anonymous namespace therefore needs a name unique within its target.
# -DCMAKE_UNITY_BUILD=OFF compiles file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

include(cmake/optional_parts.cmake)
blocksim_optional_part(BLOCKSIM_BUILD_TESTS "the GoogleTest suites" "libgtest-dev libgmock-dev")
blocksim_optional_part(BLOCKSIM_BUILD_BENCH "the Google Benchmark programs" "libbenchmark-dev")
blocksim_optional_part(BLOCKSIM_WITH_MPI "MPI ranks for studies and tunings" "libopenmpi-dev openmpi-bin")
option(BLOCKSIM_BUILD_EXAMPLES "Build the examples" ON)
# The Python package (python/, pybind11). Not with ThreadSanitizer; with AddressSanitizer the
# interpreter needs the sanitizer runtimes preloaded (scripts/test.sh, sanitize stage).
blocksim_optional_part(BLOCKSIM_BUILD_PYTHON "the Python package"
                       "python3-dev python3-numpy pybind11-dev python3-pybind11")
set(BLOCKSIM_PYTHON "/usr/bin/python3" CACHE FILEPATH "The interpreter the Python package is built for")
set(BLOCKSIM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
# Internal invariants are assert()s; ON keeps them in an optimised build (no NDEBUG), as the
# sanitizer stage of scripts/test.sh does.
option(BLOCKSIM_ASSERTS "Check internal invariants (assert) in any build type" OFF)
if(BLOCKSIM_ASSERTS)
  add_compile_options(-UNDEBUG)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

add_library(blocksim_warnings INTERFACE)
target_compile_options(blocksim_warnings INTERFACE -Wall -Wextra -Wpedantic
  # GCC 12 false positives inside std::string and Boost.Graph headers
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-maybe-uninitialized>
  # libm calls without errno bookkeeping: same results, cheaper calls on the hot path
  -fno-math-errno)
if(BLOCKSIM_SANITIZE)
  # -g1 (after the build type's -g, so it wins): line tables for the reports' stack traces,
  # without the full debug information that makes an instrumented build much slower to compile.
  target_compile_options(blocksim_warnings INTERFACE -fsanitize=${BLOCKSIM_SANITIZE} -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=all -g1)
  target_link_options(blocksim_warnings INTERFACE -fsanitize=${BLOCKSIM_SANITIZE})
endif()
install(TARGETS blocksim_warnings EXPORT blocksimTargets)

# blocksim_add_library(NAME folder SOURCES ... DEPS ...): one library per folder of the plan.
function(blocksim_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  add_library(blocksim::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/blocksim>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
                        $<BUILD_INTERFACE:blocksim_warnings>)
  install(TARGETS ${name} EXPORT blocksimTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

add_subdirectory(framework)
add_subdirectory(multibody)
add_subdirectory(blocks)
add_subdirectory(diagrams)

# The umbrella target outside projects link: blocksim::blocksim.
add_library(blocksim INTERFACE)
target_link_libraries(blocksim INTERFACE blocksim_diagrams blocksim_blocks blocksim_multibody
                      blocksim_framework)
install(TARGETS blocksim EXPORT blocksimTargets)

foreach(dir framework blocks multibody diagrams)  # framework/analysis/ included
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/blocksim/${dir}
          FILES_MATCHING PATTERN "*.h"
          PATTERN "simbody_model.h" EXCLUDE  # Simbody's headers stay out of blocksim's
          PATTERN "study.h" EXCLUDE PATTERN "study_database.h" EXCLUDE  # not installed
          PATTERN "yaml_fields.h" EXCLUDE PATTERN "params_files.h" EXCLUDE
          PATTERN "differences.h" EXCLUDE PATTERN "periodic_start.h" EXCLUDE)  # the analysis's internals
endforeach()

include(CMakePackageConfigHelpers)
install(EXPORT blocksimTargets NAMESPACE blocksim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blocksim)
configure_package_config_file(cmake/blocksimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/blocksimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blocksim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/blocksimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/blocksimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/blocksimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blocksim)

if(BLOCKSIM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(BLOCKSIM_BUILD_PYTHON_WANTED AND NOT BLOCKSIM_SANITIZE MATCHES "thread")
  add_subdirectory(python)
endif()
if(BLOCKSIM_BUILD_TESTS_WANTED)
  find_package(GTest QUIET)
  find_path(BLOCKSIM_GMOCK_INCLUDE gmock/gmock.h)
  set(found OFF)
  if(GTest_FOUND AND BLOCKSIM_GMOCK_INCLUDE)
    set(found ON)
  endif()
  blocksim_resolve_optional_part(BLOCKSIM_BUILD_TESTS ${found} "the GoogleTest suites" "libgtest-dev libgmock-dev")
endif()
if(BLOCKSIM_BUILD_BENCH_WANTED)
  find_package(benchmark QUIET)
  blocksim_resolve_optional_part(BLOCKSIM_BUILD_BENCH "${benchmark_FOUND}" "the Google Benchmark programs"
                                 "libbenchmark-dev")
endif()
# The hand-fused sine scenario: the benchmarks' speed yardstick and, in tests/, an independent
# implementation of the equations.
if(BLOCKSIM_BUILD_TESTS_ENABLED OR BLOCKSIM_BUILD_BENCH_ENABLED)
  add_library(blocksim_fused_baseline STATIC bench/fused_baseline.cc)
  target_link_libraries(blocksim_fused_baseline PUBLIC blocksim PRIVATE blocksim_warnings)
endif()
if(BLOCKSIM_BUILD_TESTS_ENABLED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BLOCKSIM_BUILD_BENCH_ENABLED)
  add_subdirectory(bench)
endif()
