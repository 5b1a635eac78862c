#include "multibody/simbody_model.h"

#include <cmath>
#include <map>
#include <string>

namespace blocksim {

namespace {

SimTK::Vec3 ToVec3(const Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

SimTK::Rotation ToRotation(const Mat3& m) {
  const SimTK::Mat33 r(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
  return SimTK::Rotation(r, true);  // validated as a rotation by RobotDescription::Validate
}

// A rotation whose `axis_of_mobilizer` (z for Pin, x for Slider) is `axis`; the identity when
// they coincide, so that an axis along the mobilizer's own stays exact.
SimTK::Rotation AlignAxis(const Vec3& axis, SimTK::CoordinateAxis axis_of_mobilizer) {
  const SimTK::Vec3 a = ToVec3(axis);
  SimTK::Vec3 own(0);
  own[axis_of_mobilizer] = 1;
  if (a == own) return SimTK::Rotation();
  return SimTK::Rotation(SimTK::UnitVec3(a), axis_of_mobilizer);
}

SimTK::UnitVec3 GravityDirection(const Vec3& g) {
  const SimTK::Vec3 v = ToVec3(g);
  return v.norm() > 0 ? SimTK::UnitVec3(v) : -SimTK::UnitVec3(SimTK::ZAxis);
}

}  // namespace

SimbodyModel::SimbodyModel(const RobotDescription& robot)
    : matter(system),
      forces(system),
      gravity(forces, matter, GravityDirection(robot.gravity_m_s2),
              ToVec3(robot.gravity_m_s2).norm()),
      num_joints(robot.num_joints()) {
  robot.Validate();
  // Bodies by index, not by handle: copying an owner handle (such as Ground's) clones the body.
  std::map<std::string, SimTK::MobilizedBodyIndex> body_of{{robot.root_link, SimTK::GroundIndex}};
  for (const JointDescription& j : robot.joints) {
    const LinkDescription& link = *robot.FindLink(j.child);
    const Mat3& ic = link.inertia_kg_m2;
    const SimTK::Vec3 com = ToVec3(link.com_m);
    // Simbody wants the inertia about the body origin: the inertia about the centre of mass
    // plus that of the mass concentrated at the centre.
    const SimTK::Inertia about_origin = SimTK::Inertia(ic[0], ic[4], ic[8], ic[1], ic[2], ic[5]) +
                                        SimTK::Inertia(com, link.mass_kg);
    const SimTK::Body::Rigid body(SimTK::MassProperties(link.mass_kg, com, about_origin));
    SimTK::MobilizedBody& parent = matter.updMobilizedBody(body_of.at(j.parent));
    const SimTK::Rotation origin = ToRotation(j.origin_rotation);
    const SimTK::Vec3 offset = ToVec3(j.origin_xyz_m);
    SimTK::MobilizedBodyIndex index;
    switch (j.type) {
      case JointType::kRevolute:
      case JointType::kContinuous: {
        const SimTK::Rotation align = AlignAxis(j.axis, SimTK::ZAxis);
        index = SimTK::MobilizedBody::Pin(parent, SimTK::Transform(origin * align, offset), body,
                                          SimTK::Transform(align))
                    .getMobilizedBodyIndex();
        break;
      }
      case JointType::kPrismatic: {
        const SimTK::Rotation align = AlignAxis(j.axis, SimTK::XAxis);
        index = SimTK::MobilizedBody::Slider(parent, SimTK::Transform(origin * align, offset), body,
                                             SimTK::Transform(align))
                    .getMobilizedBodyIndex();
        break;
      }
      case JointType::kFixed:
        index = SimTK::MobilizedBody::Weld(parent, SimTK::Transform(origin, offset), body,
                                           SimTK::Transform())
                    .getMobilizedBodyIndex();
        break;
    }
    body_of[j.child] = index;
  }
  system.realizeTopology();
}

SimbodyModel::Workspace SimbodyModel::MakeWorkspace() const {
  const int n = num_joints;
  Workspace w{system.getDefaultState(), SimTK::Vector(n, 0.0), SimTK::Vector(n, 0.0),
              SimTK::Vector(n, 0.0),    SimTK::Vector(n, 0.0), SimTK::Matrix(n, n, 0.0)};
  system.realize(w.state, SimTK::Stage::Instance);
  return w;
}

void SimbodyModel::SetState(Workspace& w, const double* q, const double* qdot) const {
  SimTK::Vector& sq = w.state.updQ();
  SimTK::Vector& su = w.state.updU();
  for (int j = 0; j < num_joints; ++j) {
    sq[j] = q[j];
    su[j] = qdot ? qdot[j] : 0.0;
  }
}

// Hot path of the Simbody plant. The operators skip the Dynamics and Acceleration stages, whose
// bookkeeping costs more than a small chain's arithmetic; Simbody still computes every term.
const SimTK::Vector& SimbodyModel::CalcAccelerations(Workspace& w, const double* q,
                                                     const double* qdot, const double* tau) const {
  SetState(w, q, qdot);
  for (int j = 0; j < num_joints; ++j) w.tau[j] = tau[j];
  system.realize(w.state, SimTK::Stage::Velocity);
  // residual = M·0 + C(q, q̇) − τ − Jᵀ F_gravity, so q̈ = −M⁻¹ residual.
  matter.calcResidualForceIgnoringConstraints(w.state, w.tau, gravity.getBodyForces(w.state),
                                              w.zero_udot, w.residual);
  matter.multiplyByMInv(w.state, w.residual, w.udot);
  w.udot.negateInPlace();
  return w.udot;
}

void SimbodyModel::CalcMassMatrix(Workspace& w, const double* q, double* m) const {
  SetState(w, q, nullptr);
  system.realize(w.state, SimTK::Stage::Position);
  matter.calcM(w.state, w.mass_matrix);
  for (int c = 0; c < num_joints; ++c) {
    for (int r = 0; r < num_joints; ++r) m[c * num_joints + r] = w.mass_matrix(r, c);
  }
}

void SimbodyModel::CalcBias(Workspace& w, const double* q, const double* qdot, double* bias) const {
  SetState(w, q, qdot);
  system.realize(w.state, SimTK::Stage::Velocity);
  // With τ = 0 and q̈ = 0 the residual is C(q, q̇) q̇ − Jᵀ F_gravity = C q̇ + G.
  matter.calcResidualForceIgnoringConstraints(w.state, w.zero_udot, gravity.getBodyForces(w.state),
                                              w.zero_udot, w.residual);
  for (int j = 0; j < num_joints; ++j) bias[j] = w.residual[j];
}

double SimbodyModel::CalcEnergy(Workspace& w, const double* q, const double* qdot) const {
  SetState(w, q, qdot);
  system.realize(w.state, SimTK::Stage::Dynamics);
  return system.calcEnergy(w.state);
}

}  // namespace blocksim
