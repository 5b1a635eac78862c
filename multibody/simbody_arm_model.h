#pragma once
// The Simbody model behind SimbodyArm: a planar serial chain of pin joints (about z) with a
// point mass at each link's tip, gravity along −y. Including this header pulls in Simbody;
// users of SimbodyArm never need it (only the benchmark's bare Simbody loop does).
#include <Simbody.h>

#include <vector>

#include "multibody/arm_model.h"

namespace blocksim {

struct SimbodyArmModel {
  explicit SimbodyArmModel(const ArmModel& arm);
  SimbodyArmModel(const SimbodyArmModel&) = delete;

  /// Writes (q, q̇) and the joint torques into `state`, realizes it through Acceleration and
  /// returns q̈: the whole cost of one derivative evaluation.
  const SimTK::Vector& CalcAccelerations(SimTK::State& state, const double* q, const double* qdot,
                                         const double* tau) const;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::DiscreteForces torques;
  std::vector<SimTK::MobilizedBody::Pin> joints;
  int num_joints;
};

}  // namespace blocksim
