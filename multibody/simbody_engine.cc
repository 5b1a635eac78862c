#include "multibody/simbody_engine.h"

#include "multibody/simbody_model.h"

namespace blocksim {

namespace {
struct ModelWorkspace final : DynamicsEngine::Workspace {
  explicit ModelWorkspace(SimbodyModel::Workspace w) : w(std::move(w)) {}
  SimbodyModel::Workspace w;
};
SimbodyModel::Workspace& Of(DynamicsEngine::Workspace& w) {
  return static_cast<ModelWorkspace&>(w).w;
}

}  // namespace

SimbodyEngine::SimbodyEngine(const RobotDescription& robot)
    : model_(std::make_unique<SimbodyModel>(robot)), num_joints_(model_->num_joints) {}

SimbodyEngine::~SimbodyEngine() = default;

std::unique_ptr<DynamicsEngine::Workspace> SimbodyEngine::MakeWorkspace() const {
  return std::make_unique<ModelWorkspace>(model_->MakeWorkspace());
}

void SimbodyEngine::CalcAccelerations(Workspace& w, const double* q, const double* qdot,
                                      const double* tau, double* qddot) const {
  if (FillNanUnlessFinite({q, qdot, tau}, num_joints_, qddot, num_joints_)) return;
  const SimTK::Vector& udot = model_->CalcAccelerations(Of(w), q, qdot, tau);
  for (int j = 0; j < num_joints_; ++j) qddot[j] = udot[j];
}

void SimbodyEngine::CalcMassMatrix(Workspace& w, const double* q, double* m) const {
  if (FillNanUnlessFinite({q}, num_joints_, m, num_joints_ * num_joints_)) return;
  model_->CalcMassMatrix(Of(w), q, m);
}

void SimbodyEngine::CalcBias(Workspace& w, const double* q, const double* qdot,
                             double* bias) const {
  if (FillNanUnlessFinite({q, qdot}, num_joints_, bias, num_joints_)) return;
  model_->CalcBias(Of(w), q, qdot, bias);
}

void SimbodyEngine::CalcGravity(Workspace& w, const double* q, double* g) const {
  if (FillNanUnlessFinite({q}, num_joints_, g, num_joints_)) return;
  model_->CalcBias(Of(w), q, nullptr, g);  // no velocities: at rest, nothing allocated
}

double SimbodyEngine::CalcEnergy(Workspace& w, const double* q, const double* qdot) const {
  double energy;
  if (FillNanUnlessFinite({q, qdot}, num_joints_, &energy, 1)) return energy;
  return model_->CalcEnergy(Of(w), q, qdot);
}

}  // namespace blocksim
