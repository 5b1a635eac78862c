#pragma once
// The Simbody model behind SimbodyArm: a planar serial chain of pin joints (about z) with a
// point mass at each link's tip, gravity along −y. Including this header pulls in Simbody;
// users of SimbodyArm never need it (only the benchmark's bare Simbody loop does).
#include <Simbody.h>

#include <vector>

#include "multibody/arm_model.h"

namespace blocksim {

struct SimbodyArmModel {
  /// What one evaluation writes: a Simbody State (its cache holds the kinematics) and the
  /// operators' vectors, allocated once. One per context.
  struct Workspace {
    SimTK::State state;
    SimTK::Vector tau, zero_udot, residual, udot;
  };

  explicit SimbodyArmModel(const ArmModel& arm);
  SimbodyArmModel(const SimbodyArmModel&) = delete;

  Workspace MakeWorkspace() const;
  /// Writes (q, q̇) into the workspace's State, realizes it through Velocity and returns
  /// q̈ = M⁻¹(τ + Jᵀ F_gravity − C(q, q̇)) from Simbody's O(n) operators: the whole cost of one
  /// derivative evaluation.
  const SimTK::Vector& CalcAccelerations(Workspace& w, const double* q, const double* qdot,
                                         const double* tau) const;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::Gravity gravity;
  std::vector<SimTK::MobilizedBody::Pin> joints;
  int num_joints;
};

}  // namespace blocksim
