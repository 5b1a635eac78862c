find_package(Simbody REQUIRED)
find_package(urdfdom REQUIRED)
# Simbody's headers do not compile as C++20 (ambiguous reversed operator==), so the sources that
# include them are built as C++17. They include only standard headers besides Simbody's
# (robot_description.h), never the framework or Eigen, so no inline code is compiled two ways.
add_library(blocksim_simbody OBJECT simbody_engine.cc simbody_model.cc)
set_target_properties(blocksim_simbody PROPERTIES CXX_STANDARD 17)
# Debian's Simbody is built without NDEBUG, and some of its inline classes change layout with
# it: code that includes Simbody headers must not define NDEBUG, or it crashes in realize().
target_compile_options(blocksim_simbody PRIVATE -UNDEBUG)
target_include_directories(blocksim_simbody PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(blocksim_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(blocksim_simbody PRIVATE SimTKsimbody blocksim_warnings)

blocksim_add_library(blocksim_multibody
  SOURCES arm_model.cc two_link_model.cc kinematics.cc analytic_two_link_arm.cc robot_description.cc
          urdf_loader.cc rigid_body_arm.cc nominal_dynamics.cc engines.cc
          featherstone_engine.cc $<TARGET_OBJECTS:blocksim_simbody>
  PUBLIC_DEPS blocksim_framework
  PRIVATE_DEPS SimTKsimbody urdfdom::urdfdom_model console_bridge::console_bridge tinyxml)
