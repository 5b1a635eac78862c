#pragma once
// URDF → RobotDescription, with urdfdom (the ROS parser). Supported: links with or without an
// <inertial> (mass, origin, full inertia tensor), joints revolute, continuous, prismatic and fixed
// with origin (xyz, rpy), axis in any direction and limits; a serial chain or a tree whose root
// link is "world" or is welded to ground. Generalized coordinates are the movable joints in
// depth-first order from the root, each link's child joints in the order the file lists them.
//
// Accepted as Drake and Gazebo accept them, each with one line in RobotDescription::warnings
// naming the joint: a joint whose parent is "world" when no <link name="world"/> is declared
// (the fixed world), a revolute or prismatic joint without <limit>, a <limit> without velocity
// or effort, and one without lower and upper (unlimited: none is enforced anyway). Ignored:
// <dynamics> (the plant's friction is the actuators' model), visuals, collisions, transmissions.
//
// Anything unsupported or wrong throws std::invalid_argument naming the file and the line (for
// malformed XML), the link or the joint: a missing file, malformed XML, a floating, planar or
// mimic joint, a missing parent, a closed loop, a negative mass, a non-physical inertia, a zero
// axis, a joint that moves only massless links (see RobotDescription::Validate).
#include <optional>
#include <string>

#include "multibody/robot_description.h"

namespace blocksim {

struct UrdfOptions {
  /// Gravity in the root frame [m/s²]; URDF has no gravity, so the default is ROS's (0, 0, −9.81).
  Vec3 gravity_m_s2{0, 0, -9.81};
};

/// Loads the URDF file at `path`.
RobotDescription LoadUrdf(const std::string& path, const UrdfOptions& options = {});
/// Parses URDF text; `source` names it in messages (a file name, or "<string>").
RobotDescription ParseUrdf(const std::string& xml, const std::string& source,
                           const UrdfOptions& options = {});

}  // namespace blocksim
