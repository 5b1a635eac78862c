#pragma once
// SimbodyEngine: the Simbody model of a RobotDescription behind a plain interface (pointers to
// doubles), so that the blocks that use it include neither Simbody nor anything compiled the way
// Simbody must be (C++17, no NDEBUG). Only simbody_engine.cc sees Simbody.
//
// Thread safety: the engine is immutable; all scratch lives in a Workspace, one per context or
// thread.
#include <memory>

#include "multibody/robot_description.h"

namespace blocksim {

struct SimbodyModel;

class SimbodyEngine {
 public:
  /// A Simbody State and the operators' vectors; opaque here.
  class Workspace {
   public:
    virtual ~Workspace() = default;
  };

  /// Every Calc gives NaN for a state or force that is not finite (never a Simbody exception).
  /// Validates `robot` and builds its Simbody system.
  explicit SimbodyEngine(const RobotDescription& robot);
  ~SimbodyEngine();
  SimbodyEngine(const SimbodyEngine&) = delete;
  SimbodyEngine& operator=(const SimbodyEngine&) = delete;

  int num_joints() const { return num_joints_; }
  std::unique_ptr<Workspace> MakeWorkspace() const;
  /// q̈ [n] from q, q̇ and the joint forces τ [n].
  void CalcAccelerations(Workspace& w, const double* q, const double* qdot, const double* tau,
                         double* qddot) const;
  /// M(q) [n × n], column-major.
  void CalcMassMatrix(Workspace& w, const double* q, double* m) const;
  /// C(q, q̇) q̇ + G(q) [n].
  void CalcBias(Workspace& w, const double* q, const double* qdot, double* bias) const;
  /// G(q) [n]: the bias at rest.
  void CalcGravity(Workspace& w, const double* q, double* g) const;
  /// Kinetic plus gravitational potential energy [J].
  double CalcEnergy(Workspace& w, const double* q, const double* qdot) const;

 private:
  std::unique_ptr<SimbodyModel> model_;
  int num_joints_;
};

}  // namespace blocksim
