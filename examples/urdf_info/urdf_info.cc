// Prints the model a URDF file loads to, so that a user can check their file: each movable joint
// (name, type, axis, limits), each link's mass, then M(q) and C(q, q̇) q̇ + G(q) at the given
// state (default zeros), computed by the engine chosen (--engine, default featherstone), with 17
// significant digits. What the file states only by a convention of Drake or Gazebo (an
// undeclared world, a missing limit) is one warning line each on stderr.
//   build/examples/urdf_info models/three_link_arm.urdf --q 0.1,0.2,0.3 --qdot 0,0,1
// A bad file or state prints one line naming the culprit and exits with code 2.
#include <cstdio>
#include <iostream>

#include "examples/common/command_line.h"
#include "examples/common/text_output.h"
#include "multibody/engines.h"
#include "multibody/nominal_dynamics.h"
#include "multibody/urdf_loader.h"

using namespace blocksim;

namespace {

std::string Vec(const Vec3& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%.17g, %.17g, %.17g)", v[0], v[1], v[2]);
  return buf;
}

void PrintRow(const std::string& label, const Eigen::VectorXd& row) {
  std::printf("  %-10s", label.c_str());
  for (int k = 0; k < row.size(); ++k) std::printf(" % .17g", row[k]);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  CommandLine app("blocksim example: what a URDF file loads to");
  std::string path;
  std::vector<double> q_arg, qdot_arg, gravity_arg{0, 0, -9.81};
  std::string engine = "featherstone";
  app.Add("file", path, "URDF file").Required();
  app.Add("--q", q_arg, "joint positions q1,q2,... [rad or m] (default zeros)")
      .List(',')
      .Check(cli::kFinite);
  app.Add("--qdot", qdot_arg, "joint velocities [rad/s or m/s] (default zeros)")
      .List(',')
      .Check(cli::kFinite);
  app.Add("--gravity", gravity_arg, "gravity gx,gy,gz [m/s^2] in the root frame")
      .List(',')
      .Check(cli::kFinite)
      .Count(3)
      .ShowDefault();
  app.Add("--engine", engine, JoinNames(EngineNames())).ShowDefault();
  if (const auto exit_code = app.Parse(argc, argv)) return *exit_code;

  try {
    UrdfOptions options;
    options.gravity_m_s2 = {gravity_arg[0], gravity_arg[1], gravity_arg[2]};
    const Engine dynamics_engine = ParseEngine(engine);
    const RobotDescription robot = LoadUrdf(path, options);
    PrintWarnings(robot.warnings);
    const int n = robot.num_joints();
    if (n == 0) throw std::invalid_argument(path + ": the robot has no movable joint");
    auto state = [&](const std::vector<double>& v, const char* name) {
      if (v.empty()) return Eigen::VectorXd::Zero(n).eval();
      if (static_cast<int>(v.size()) != n) {
        throw std::invalid_argument(std::string("--") + name + " has " + std::to_string(v.size()) +
                                    " values, the robot has " + std::to_string(n) + " joints");
      }
      return Eigen::Map<const Eigen::VectorXd>(v.data(), n).eval();
    };
    const Eigen::VectorXd q = state(q_arg, "q"), qdot = state(qdot_arg, "qdot");

    std::printf("robot %s (%s): %d joints, root link %s, gravity %s m/s^2\n", robot.name.c_str(),
                path.c_str(), n, robot.root_link.c_str(), Vec(robot.gravity_m_s2).c_str());
    std::printf("joints (generalized coordinates in this order):\n");
    int index = 0;
    for (const JointDescription* j : robot.movable_joints()) {
      std::printf("  %d %s %s parent %s child %s axis %s", ++index, j->name.c_str(),
                  JointTypeName(j->type).c_str(), j->parent.c_str(), j->child.c_str(),
                  Vec(j->axis).c_str());
      if (j->limits.has_position_limits)
        std::printf(" limits [%.17g, %.17g]", j->limits.lower, j->limits.upper);
      if (j->limits.effort > 0) std::printf(" effort %.17g", j->limits.effort);
      if (j->limits.velocity > 0) std::printf(" velocity %.17g", j->limits.velocity);
      std::printf("\n");
    }
    for (const JointDescription& j : robot.joints) {
      if (!j.is_movable())
        std::printf("  - %s fixed parent %s child %s\n", j.name.c_str(), j.parent.c_str(),
                    j.child.c_str());
    }
    std::printf("links:\n");
    for (const LinkDescription& l : robot.links) {
      std::printf("  %s mass %.17g kg com %s\n", l.name.c_str(), l.mass_kg, Vec(l.com_m).c_str());
    }
    const RigidBodyNominalDynamics dynamics(robot, dynamics_engine);
    std::printf("dynamics by the %s engine:\n", engine.c_str());
    const Eigen::MatrixXd m = dynamics.MassMatrix(q);
    const Eigen::VectorXd bias = dynamics.Bias(q, qdot), gravity = dynamics.GravityVector(q);
    PrintRow("q", q);
    PrintRow("qdot", qdot);
    std::printf("M(q):\n");
    for (int r = 0; r < n; ++r) PrintRow("", m.row(r).transpose());
    std::printf("C(q, qdot) qdot + G(q):\n");
    PrintRow("", bias);
    std::printf("G(q):\n");
    PrintRow("", gravity);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
