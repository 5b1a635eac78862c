#pragma once
// Choosing a dynamics engine by name, for files, command lines and Python:
//   simbody       Simbody (the reference; 4.8 µs per q̈ for 2 joints, 8.6 µs for 7)
//   featherstone  FeatherstoneEngine (the recursive O(n) algorithms; docs/robots.md has its
//   figures)
#include <memory>
#include <string>

#include "framework/fields.h"
#include "multibody/dynamics_engine.h"
#include "multibody/robot_description.h"

namespace blocksim {

/// {kSimbody, "simbody"}, {kFeatherstone, "featherstone"}.
const NameTable<Engine>& EngineNames();
/// The engine named `name`; anything else throws listing the valid names.
Engine ParseEngine(const std::string& name);
/// `engine`'s model of `robot`; throws std::invalid_argument when the robot does not validate.
std::unique_ptr<DynamicsEngine> MakeDynamicsEngine(const RobotDescription& robot, Engine engine);

}  // namespace blocksim
