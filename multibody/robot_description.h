#pragma once
// RobotDescription: a rigid-body tree as data — links with mass properties, joints with their
// frames, axes and limits, and gravity — in plain standard types (no Eigen, no Simbody), because
// both the C++20 side (URDF loader, blocks) and the C++17 Simbody side read it.
//
// Frames follow URDF: a joint's origin is the pose of the joint frame in the parent link's frame,
// and the child link's frame is the joint frame (at q = 0). A revolute or continuous joint turns
// the child about `axis` (a unit vector in the joint frame) by q [rad]; a prismatic joint slides
// it along `axis` by q [m]; a fixed joint welds it.
#include <array>
#include <string>
#include <vector>

namespace blocksim {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;  // row-major

struct LinkDescription {
  std::string name;
  double mass_kg = 0;
  Vec3 com_m{0, 0, 0};   // centre of mass in the link frame
  Mat3 inertia_kg_m2{};  // about the centre of mass, in the link frame's axes
};

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };
/// "revolute", "continuous", "prismatic", "fixed".
std::string JointTypeName(JointType type);

struct JointLimits {
  bool has_position_limits = false;  // revolute and prismatic joints of a URDF have them
  double lower = 0, upper = 0;       // [rad] or [m]
  double effort = 0;                 // [Nm] or [N]; 0: not given
  double velocity = 0;               // [rad/s] or [m/s]; 0: not given
};

struct JointDescription {
  std::string name;
  JointType type = JointType::kRevolute;
  std::string parent, child;   // link names
  Vec3 origin_xyz_m{0, 0, 0};  // joint frame in the parent link frame
  Mat3 origin_rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 axis{0, 0, 1};  // unit vector in the joint frame (unused when fixed)
  JointLimits limits;
  bool is_movable() const { return type != JointType::kFixed; }
};

struct RobotDescription {
  std::string name;
  std::string source;                    // the file it came from, for messages
  std::string root_link;                 // welded to ground ("world" is a link of its own)
  std::vector<LinkDescription> links;    // root first, then in the order of `joints`' children
  std::vector<JointDescription> joints;  // each after its parent's joint (depth first)
  Vec3 gravity_m_s2{0, 0, -9.81};
  /// What the loader accepted by a convention of Drake and Gazebo that URDF itself does not
  /// state (an undeclared "world", a missing <limit>), one line each naming the joint.
  std::vector<std::string> warnings;

  /// The movable joints in `joints` order: generalized coordinate j is movable_joints()[j].
  int num_joints() const;
  std::vector<const JointDescription*> movable_joints() const;
  const LinkDescription* FindLink(const std::string& name) const;
  LinkDescription* FindLink(const std::string& name);

  /// Adds a point mass [kg] at `point_m` (link frame) to the link named `link`, keeping the
  /// link's mass properties exact (new centre of mass, parallel-axis inertia). Throws if the link
  /// is unknown or the mass negative.
  void AddPointMass(const std::string& link, const Vec3& point_m, double mass_kg);

  /// Checks everything a simulation relies on and throws std::invalid_argument naming the
  /// source, the link or joint and the value: a tree rooted at root_link (no missing parent, no
  /// link with two parents, no loop, no link unreachable), finite values, mass ≥ 0, an inertia
  /// that is symmetric, positive semi-definite and obeys the triangle inequality, unit axes,
  /// lower ≤ upper, and no movable joint that moves only massless links (its mass matrix would
  /// be singular).
  void Validate() const;
};

}  // namespace blocksim
