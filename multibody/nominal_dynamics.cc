#include "multibody/nominal_dynamics.h"

#include "multibody/engines.h"

namespace blocksim {

Eigen::MatrixXd NominalDynamics::MassMatrix(const ConstVectorView& q) const {
  Eigen::MatrixXd m(num_joints(), num_joints());
  CalcMassMatrix(q, m);
  return m;
}

Eigen::VectorXd NominalDynamics::Bias(const ConstVectorView& q, const ConstVectorView& qdot) const {
  Eigen::VectorXd bias(num_joints());
  CalcBias(q, qdot, bias);
  return bias;
}

Eigen::VectorXd NominalDynamics::GravityVector(const ConstVectorView& q) const {
  Eigen::VectorXd g(num_joints());
  CalcGravity(q, g);
  return g;
}

RigidBodyNominalDynamics::RigidBodyNominalDynamics(const RobotDescription& robot, Engine engine)
    : engine_(MakeDynamicsEngine(robot, engine)), num_joints_(engine_->num_joints()) {}

RigidBodyNominalDynamics::~RigidBodyNominalDynamics() = default;

RigidBodyNominalDynamics::WorkspacePtr RigidBodyNominalDynamics::Take() const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!pool_.empty()) {
      WorkspacePtr w = std::move(pool_.back());
      pool_.pop_back();
      return w;
    }
  }
  return engine_->MakeWorkspace();
}

void RigidBodyNominalDynamics::Give(WorkspacePtr w) const {
  std::lock_guard<std::mutex> lock(mutex_);
  pool_.push_back(std::move(w));
}

// An Eigen::Ref to a vector is contiguous (inner stride 1), so its data() is what the engine reads.
void RigidBodyNominalDynamics::CalcMassMatrix(const ConstVectorView& q,
                                              Eigen::Ref<Eigen::MatrixXd> m) const {
  WorkspacePtr w = Take();
  if (m.outerStride() == num_joints_) {
    engine_->CalcMassMatrix(*w, q.data(), m.data());
  } else {  // a block of a larger matrix
    Eigen::MatrixXd whole(num_joints_, num_joints_);
    engine_->CalcMassMatrix(*w, q.data(), whole.data());
    m = whole;
  }
  Give(std::move(w));
}

void RigidBodyNominalDynamics::CalcBias(const ConstVectorView& q, const ConstVectorView& qdot,
                                        Eigen::Ref<Eigen::VectorXd> bias) const {
  WorkspacePtr w = Take();
  engine_->CalcBias(*w, q.data(), qdot.data(), bias.data());
  Give(std::move(w));
}

void RigidBodyNominalDynamics::CalcGravity(const ConstVectorView& q,
                                           Eigen::Ref<Eigen::VectorXd> g) const {
  WorkspacePtr w = Take();
  engine_->CalcGravity(*w, q.data(), g.data());
  Give(std::move(w));
}

}  // namespace blocksim
