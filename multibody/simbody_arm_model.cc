#include "multibody/simbody_arm_model.h"

namespace blocksim {

SimbodyArmModel::SimbodyArmModel(const ArmModel& arm)
    : matter(system),
      forces(system),
      gravity(forces, matter, -SimTK::YAxis, arm.gravity_m_s2),
      num_joints(arm.num_joints()) {
  arm.Validate("SimbodyArmModel");
  // By index, not by handle: copying an owner handle (such as Ground's) clones the body.
  SimTK::MobilizedBodyIndex parent = SimTK::GroundIndex;
  SimTK::Vec3 joint_in_parent(0);  // where this link's pin sits in the parent's frame
  for (int j = 0; j < arm.num_joints(); ++j) {
    const double length = arm.links[j].length_m;
    const double mass = arm.tip_mass_kg(j);
    const SimTK::Vec3 tip(length, 0, 0);
    // A point mass at the tip: inertia about the body origin is that of the point alone.
    SimTK::Body::Rigid body(SimTK::MassProperties(mass, tip, SimTK::Inertia(tip, mass)));
    joints.emplace_back(matter.updMobilizedBody(parent), SimTK::Transform(joint_in_parent), body,
                        SimTK::Transform());
    parent = joints.back().getMobilizedBodyIndex();
    joint_in_parent = tip;
  }
  system.realizeTopology();
}

SimbodyArmModel::Workspace SimbodyArmModel::MakeWorkspace() const {
  Workspace w{system.getDefaultState(), SimTK::Vector(num_joints, 0.0), SimTK::Vector(num_joints, 0.0),
              SimTK::Vector(num_joints, 0.0), SimTK::Vector(num_joints, 0.0)};
  system.realize(w.state, SimTK::Stage::Instance);
  return w;
}

// Hot path of the Simbody plant. The operators skip the Dynamics and Acceleration stages, whose
// bookkeeping costs more than a 2-link chain's arithmetic; Simbody still computes every term.
const SimTK::Vector& SimbodyArmModel::CalcAccelerations(Workspace& w, const double* q,
                                                        const double* qdot,
                                                        const double* tau) const {
  SimTK::Vector& sq = w.state.updQ();
  SimTK::Vector& su = w.state.updU();
  for (int j = 0; j < num_joints; ++j) {
    sq[j] = q[j];
    su[j] = qdot[j];
    w.tau[j] = tau[j];
  }
  system.realize(w.state, SimTK::Stage::Velocity);
  // residual = M·0 + C(q, q̇) − τ − Jᵀ F_gravity, so q̈ = −M⁻¹ residual.
  matter.calcResidualForceIgnoringConstraints(w.state, w.tau, gravity.getBodyForces(w.state),
                                              w.zero_udot, w.residual);
  matter.multiplyByMInv(w.state, w.residual, w.udot);
  w.udot.negateInPlace();
  return w.udot;
}

}  // namespace blocksim
