#pragma once
// FeatherstoneEngine: a RobotDescription's dynamics by the recursive algorithms of Featherstone's
// "Rigid Body Dynamics Algorithms" (2008), in Eigen with 3-vector spatial algebra:
//   q̈         the Articulated Body Algorithm (Table 7.1), O(n)
//   M(q)       the Composite Rigid Body Algorithm (Table 6.2)
//   C q̇ + G    the Recursive Newton–Euler Algorithm (Table 5.1) at q̈ = 0, gravity as a base
//              acceleration of −g
// Every spatial quantity is kept in world coordinates about the world's origin, so that a parent
// adds its children's terms without a transform between bodies (Featherstone 2008, §2.9 and
// §7.3): per body and evaluation, one pose and one inertia moved to the world. One body per
// movable joint; the links behind a fixed joint are merged into the body they are welded to when
// the engine is built (their mass properties summed exactly), those welded to the root into the
// fixed world. Revolute, continuous, prismatic and fixed joints. No allocation after
// MakeWorkspace. Checked against SimbodyEngine (tests/multibody/featherstone_test.cc).
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "multibody/dynamics_engine.h"
#include "multibody/robot_description.h"

namespace blocksim {

class FeatherstoneEngine final : public DynamicsEngine {
 public:
  /// Validates `robot` (RobotDescription::Validate) and merges its fixed joints.
  explicit FeatherstoneEngine(const RobotDescription& robot);

  int num_joints() const override { return static_cast<int>(bodies_.size()); }
  std::unique_ptr<Workspace> MakeWorkspace() const override;
  void CalcAccelerations(Workspace& w, const double* q, const double* qdot, const double* tau,
                         double* qddot) const override;
  void CalcMassMatrix(Workspace& w, const double* q, double* m) const override;
  void CalcBias(Workspace& w, const double* q, const double* qdot, double* bias) const override;
  void CalcGravity(Workspace& w, const double* q, double* g) const override;
  double CalcEnergy(Workspace& w, const double* q, const double* qdot) const override;

  /// A rigid body's mass properties about its frame's origin: mass, first moment h = m c
  /// (c the centre of mass) and the rotational inertia about the origin.
  struct Inertia {
    double mass = 0;
    Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
    Eigen::Matrix3d about_origin = Eigen::Matrix3d::Zero();
  };
  /// The body moved by movable joint j (the j-th generalized coordinate).
  struct Body {
    int parent = -1;  // the body moved by the parent joint; −1: the fixed world
    // The joint frame in the parent body's frame; the body's frame is the joint frame turned by
    // q about `axis` (revolute) or moved by q along it (prismatic).
    Eigen::Matrix3d joint_rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d joint_origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the body's frame
    bool prismatic = false;
    Inertia inertia;  // in the body's frame, the links welded to it included
    // joint_rotation · R(axis, q) = turn_fixed + cos q · turn_cos + sin q · turn_sin.
    Eigen::Matrix3d turn_fixed, turn_cos, turn_sin;
  };
  const std::vector<Body>& bodies() const { return bodies_; }

 private:
  void CalcKinematics(Workspace& w, const double* q) const;

  std::vector<Body> bodies_;
  Eigen::Vector3d gravity_;
  double world_potential_energy_ = 0;  // of the links welded to the root (constant)
};

}  // namespace blocksim
