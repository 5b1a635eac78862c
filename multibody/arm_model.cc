#include "multibody/arm_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace blocksim {

ArmModel ArmModel::ScorbotPaper() {
  ArmModel arm;
  arm.links = {{0.30, 12.1}, {0.41, 3.59}};
  return arm;
}

double ArmModel::tip_mass_kg(int j) const {
  return links[j].mass_kg + (j == num_joints() - 1 ? payload_kg : 0.0);
}

void ArmModel::Validate(const std::string& who) const {
  if (links.empty()) throw std::invalid_argument(who + ": the arm needs at least one link");
  CheckFields(*this, who, -1);
}

RobotDescription PlanarArmDescription(const ArmModel& arm) {
  arm.Validate("ArmModel");
  RobotDescription robot;
  robot.name = "planar_arm";
  robot.source = "ArmModel";
  robot.root_link = "base";
  robot.links.push_back({"base", 0.0, {0, 0, 0}, {}});
  robot.gravity_m_s2 = {0, -arm.gravity_m_s2, 0};
  std::string parent = "base";
  double parent_length = 0;
  for (int j = 0; j < arm.num_joints(); ++j) {
    const std::string index = std::to_string(j + 1);
    const double length = arm.links[j].length_m;
    robot.links.push_back({"link" + index, arm.tip_mass_kg(j), {length, 0, 0}, {}});
    JointDescription joint;
    joint.name = "joint" + index;
    joint.type = JointType::kContinuous;
    joint.parent = parent;
    joint.child = "link" + index;
    joint.origin_xyz_m = {parent_length, 0, 0};
    joint.axis = {0, 0, 1};
    robot.joints.push_back(joint);
    parent = joint.child;
    parent_length = length;
  }
  return robot;
}

}  // namespace blocksim
