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
  auto fail = [&](const std::string& field, double value, const char* rule) {
    std::ostringstream msg;
    msg << who << ": " << field << " = " << value << ", must be " << rule;
    throw std::invalid_argument(msg.str());
  };
  if (links.empty()) throw std::invalid_argument(who + ": the arm needs at least one link");
  for (std::size_t j = 0; j < links.size(); ++j) {
    const std::string link = "links[" + std::to_string(j) + "]";
    if (!(links[j].length_m > 0) || !std::isfinite(links[j].length_m)) fail(link + ".length_m", links[j].length_m, "> 0");
    if (!(links[j].mass_kg > 0) || !std::isfinite(links[j].mass_kg)) fail(link + ".mass_kg", links[j].mass_kg, "> 0");
  }
  if (!(payload_kg >= 0) || !std::isfinite(payload_kg)) fail("payload_kg", payload_kg, ">= 0");
  if (!(gravity_m_s2 >= 0) || !std::isfinite(gravity_m_s2)) fail("gravity_m_s2", gravity_m_s2, ">= 0");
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
