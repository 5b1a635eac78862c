#include "multibody/simbody_arm_model.h"

namespace blocksim {

SimbodyArmModel::SimbodyArmModel(const ArmModel& arm)
    : matter(system), forces(system), torques(forces, matter), num_joints(arm.num_joints()) {
  arm.Validate("SimbodyArmModel");
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, arm.gravity_m_s2);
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

// Hot path of the Simbody plant.
const SimTK::Vector& SimbodyArmModel::CalcAccelerations(SimTK::State& state, const double* q,
                                                        const double* qdot,
                                                        const double* tau) const {
  SimTK::Vector& sq = state.updQ();
  SimTK::Vector& su = state.updU();
  for (int j = 0; j < num_joints; ++j) {
    sq[j] = q[j];
    su[j] = qdot[j];
  }
  for (int j = 0; j < num_joints; ++j) {
    torques.setOneMobilityForce(state, joints[j], SimTK::MobilizerUIndex(0), tau[j]);
  }
  system.realize(state, SimTK::Stage::Acceleration);
  return state.getUDot();
}

}  // namespace blocksim
