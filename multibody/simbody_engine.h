#pragma once
// SimbodyEngine: the Simbody model of a RobotDescription as a DynamicsEngine, so that the blocks
// that use it include neither Simbody nor anything compiled the way Simbody must be (C++17, no
// NDEBUG). Only simbody_engine.cc sees Simbody. The reference the other engine is tested
// against.
#include <memory>

#include "multibody/dynamics_engine.h"
#include "multibody/robot_description.h"

namespace blocksim {

struct SimbodyModel;

class SimbodyEngine final : public DynamicsEngine {
 public:
  /// Validates `robot` and builds its Simbody system.
  explicit SimbodyEngine(const RobotDescription& robot);
  ~SimbodyEngine() override;
  SimbodyEngine(const SimbodyEngine&) = delete;
  SimbodyEngine& operator=(const SimbodyEngine&) = delete;

  int num_joints() const override { return num_joints_; }
  std::unique_ptr<Workspace> MakeWorkspace() const override;
  void CalcAccelerations(Workspace& w, const double* q, const double* qdot, const double* tau,
                         double* qddot) const override;
  void CalcMassMatrix(Workspace& w, const double* q, double* m) const override;
  void CalcBias(Workspace& w, const double* q, const double* qdot, double* bias) const override;
  void CalcGravity(Workspace& w, const double* q, double* g) const override;
  double CalcEnergy(Workspace& w, const double* q, const double* qdot) const override;

 private:
  std::unique_ptr<SimbodyModel> model_;
  int num_joints_;
};

}  // namespace blocksim
