#pragma once
// The Simbody model of a RobotDescription: one mobilized body per link (Pin for revolute and
// continuous joints, Slider for prismatic, Weld for fixed), Force::Gravity. Including this header
// pulls in Simbody and must be compiled as Simbody is (C++17, no NDEBUG): only simbody_engine.cc
// and the benchmark's bare Simbody loop include it, and it is not installed.
#include <Simbody.h>

#include <vector>

#include "multibody/robot_description.h"

namespace blocksim {

struct SimbodyModel {
  /// What one evaluation writes: a Simbody State (its cache holds the kinematics) and the
  /// operators' vectors, allocated once. One per context (or per thread).
  struct Workspace {
    SimTK::State state;
    SimTK::Vector tau, zero_udot, residual, udot;
    SimTK::Matrix mass_matrix;
  };

  explicit SimbodyModel(const RobotDescription& robot);
  SimbodyModel(const SimbodyModel&) = delete;

  Workspace MakeWorkspace() const;
  /// Writes (q, q̇) into the workspace's State, realizes it through Velocity and returns
  /// q̈ = M⁻¹(τ + Jᵀ F_gravity − C(q, q̇)) from Simbody's O(n) operators: the whole cost of one
  /// derivative evaluation.
  const SimTK::Vector& CalcAccelerations(Workspace& w, const double* q, const double* qdot,
                                         const double* tau) const;
  /// M(q), written column-major into `m` (n × n).
  void CalcMassMatrix(Workspace& w, const double* q, double* m) const;
  /// C(q, q̇) q̇ + G(q): the joint forces that hold the motion (q, q̇) at zero acceleration.
  void CalcBias(Workspace& w, const double* q, const double* qdot, double* bias) const;
  /// Kinetic plus gravitational potential energy (zero potential at the root's origin).
  double CalcEnergy(Workspace& w, const double* q, const double* qdot) const;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::Gravity gravity;
  int num_joints;

 private:
  void SetState(Workspace& w, const double* q, const double* qdot) const;  // qdot null: at rest
};

}  // namespace blocksim
