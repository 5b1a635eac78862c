#include "bench/serial_chain.h"

#include <algorithm>
#include <string>

#include "multibody/arm_model.h"

namespace blocksim::bench {

RobotDescription SerialChain(int num_joints) {
  RobotDescription robot;
  robot.name = "chain" + std::to_string(num_joints);
  robot.source = robot.name;
  robot.root_link = "base";
  robot.links.push_back({"base", 0.0, {0, 0, 0}, {}});
  std::string parent = "base";
  for (int j = 0; j < num_joints; ++j) {
    const std::string link = "link" + std::to_string(j + 1);
    const double mass = std::max(4.0 - 0.4 * j, 0.4);  // lighter outwards
    // A rod along x with an off-diagonal product of inertia: a full tensor.
    robot.links.push_back(
        {link, mass, {0.15, 0.01, 0}, {0.002, 0.0005, 0, 0.0005, 0.03, 0, 0, 0, 0.03}});
    JointDescription joint;
    joint.name = "joint" + std::to_string(j + 1);
    joint.type = JointType::kRevolute;
    joint.parent = parent;
    joint.child = link;
    joint.origin_xyz_m = {j == 0 ? 0.0 : 0.3, 0, 0};
    joint.axis = j % 2 == 0 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
    robot.joints.push_back(joint);
    parent = link;
  }
  return robot;
}

void PerturbState(double* x, int num_joints, double& phase) {
  const int n = num_joints;
  phase = phase < 1 ? phase + 1e-3 : 0;
  for (int j = 0; j < n; ++j) {
    x[j] = 0.1 * (j + 1) + (j % 2 ? 0.5 : 1.0) * phase;
    x[n + j] = 0.3 - 0.1 * j + 0.1 * phase;
  }
}

RobotDescription ScorbotPaperDescription() {
  return PlanarArmDescription(ArmModel::ScorbotPaper());
}

}  // namespace blocksim::bench
