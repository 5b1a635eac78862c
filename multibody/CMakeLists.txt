find_package(Simbody REQUIRED)
# Simbody's headers do not compile as C++20 (ambiguous reversed operator==), so the two
# sources that include them are built as C++17; nothing else sees Simbody.
add_library(blocksim_simbody OBJECT simbody_arm.cc simbody_arm_model.cc)
set_target_properties(blocksim_simbody PROPERTIES CXX_STANDARD 17)
# Debian's Simbody is built without NDEBUG, and some of its inline classes change layout with
# it: code that includes Simbody headers must not define NDEBUG, or it crashes in realize().
target_compile_options(blocksim_simbody PRIVATE -UNDEBUG)
target_include_directories(blocksim_simbody PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(blocksim_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(blocksim_simbody PRIVATE Eigen3::Eigen SimTKsimbody blocksim_warnings)

blocksim_add_library(blocksim_multibody
  SOURCES arm_model.cc two_link_model.cc kinematics.cc analytic_two_link_arm.cc
          $<TARGET_OBJECTS:blocksim_simbody>
  PUBLIC_DEPS blocksim_framework
  PRIVATE_DEPS SimTKsimbody)
