#pragma once
// NominalDynamics: what a model-based controller knows of the arm (CONTROL.md 4.1): the mass
// matrix M(q), the bias C(q, q̇) q̇ + G(q) and gravity G(q), for n joints. Controller blocks see
// only this interface, never a concrete arm, so the model they are given may differ from the
// plant (a deliberately wrong model is a robustness test).
//
// Two implementations: TwoLinkModel (eq. 67 in closed form) and RigidBodyNominalDynamics (any
// RobotDescription, e.g. from a URDF file, computed by a DynamicsEngine). Both are thread-safe.
#include <Eigen/Dense>
#include <memory>
#include <mutex>
#include <vector>

#include "multibody/dynamics_engine.h"
#include "multibody/robot_description.h"

namespace blocksim {

class NominalDynamics {
 public:
  using ConstVectorView = Eigen::Ref<const Eigen::VectorXd>;
  virtual ~NominalDynamics() = default;

  virtual int num_joints() const = 0;
  /// M(q) into `m` (n × n; a fixed-size matrix binds too).
  virtual void CalcMassMatrix(const ConstVectorView& q, Eigen::Ref<Eigen::MatrixXd> m) const = 0;
  /// C(q, q̇) q̇ + G(q) into `bias` [n].
  virtual void CalcBias(const ConstVectorView& q, const ConstVectorView& qdot,
                        Eigen::Ref<Eigen::VectorXd> bias) const = 0;
  /// G(q) into `g` [n].
  virtual void CalcGravity(const ConstVectorView& q, Eigen::Ref<Eigen::VectorXd> g) const = 0;

  /// Conveniences that allocate (not for inner loops).
  Eigen::MatrixXd MassMatrix(const ConstVectorView& q) const;
  Eigen::VectorXd Bias(const ConstVectorView& q, const ConstVectorView& qdot) const;
  Eigen::VectorXd GravityVector(const ConstVectorView& q) const;
};

/// The nominal dynamics of a RobotDescription (for example LoadUrdf's), computed by `engine`
/// (multibody/engines.h): M(q) by the composite rigid-body algorithm (Simbody: calcM), the bias
/// by inverse dynamics at zero acceleration.
class RigidBodyNominalDynamics final : public NominalDynamics {
 public:
  explicit RigidBodyNominalDynamics(const RobotDescription& robot,
                                    Engine engine = Engine::kFeatherstone);
  ~RigidBodyNominalDynamics() override;

  int num_joints() const override { return num_joints_; }
  void CalcMassMatrix(const ConstVectorView& q, Eigen::Ref<Eigen::MatrixXd> m) const override;
  void CalcBias(const ConstVectorView& q, const ConstVectorView& qdot,
                Eigen::Ref<Eigen::VectorXd> bias) const override;
  void CalcGravity(const ConstVectorView& q, Eigen::Ref<Eigen::VectorXd> g) const override;

 private:
  using WorkspacePtr = std::unique_ptr<DynamicsEngine::Workspace>;
  WorkspacePtr Take() const;  // a free workspace from the pool, or a new one
  void Give(WorkspacePtr w) const;

  std::unique_ptr<DynamicsEngine> engine_;
  int num_joints_;
  mutable std::mutex mutex_;  // guards the pool: concurrent calls each take their own workspace
  mutable std::vector<WorkspacePtr> pool_;
};

}  // namespace blocksim
