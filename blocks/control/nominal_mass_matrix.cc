#include "blocks/control/nominal_mass_matrix.h"

#include "blocks/control/joint_math.h"

namespace blocksim {

NominalMassMatrix::NominalMassMatrix(std::shared_ptr<const NominalDynamics> model, std::string name)
    : LeafSystem(std::move(name)) {
  if (!model) ThrowInvalid("no nominal model (NominalDynamics) given");
  n_ = model->num_joints();
  if (const std::string problem = JointCountProblem(n_); !problem.empty()) {
    ThrowInvalid("the nominal model has " + problem);
  }
  model_ = std::move(model);
  q_ = DeclareInputPort("q", n_).index();
  DeclareOutputPort("M_n", n_ * n_, &NominalMassMatrix::CalcM, DirectFeedthrough::All(),
                    ReadsTimeOrState::kNo);
  DeclareOutputPort("g_n", n_ * n_, &NominalMassMatrix::CalcGn, DirectFeedthrough::All(),
                    ReadsTimeOrState::kNo);
  entry_ = DeclareCacheEntry(2 * n_ * n_, &NominalMassMatrix::CalcMassEntry);
}

void NominalMassMatrix::CalcMassEntry(const LeafContext& c, VectorRef m_and_inverse) const {
  JointMatrix m(n_, n_), inverse;
  model_->CalcMassMatrix(c.input(q_), m);
  InvertMassMatrix(m, inverse);
  Eigen::Map<Eigen::MatrixXd>(m_and_inverse.data(), n_, n_) = m;
  Eigen::Map<Eigen::MatrixXd>(m_and_inverse.data() + n_ * n_, n_, n_) = inverse;
}

}  // namespace blocksim
