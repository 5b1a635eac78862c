#include "blocks/control/projection_adaptation.h"

#include <algorithm>
#include <cmath>

#include "framework/format.h"

namespace blocksim {

ProjectionAdaptation::ProjectionAdaptation(const ProjectionAdaptationParams& params, std::string name)
    : LeafSystem(std::move(name)), p_(params) {
  const auto n = p_.initial.size();
  if (n == 0) ThrowInvalid("initial is empty");
  if (p_.gain.size() != n || p_.lower.size() != n || p_.upper.size() != n) {
    ThrowInvalid("gain, lower, upper and initial must have the same size (" + std::to_string(n) + ")");
  }
  if (!(p_.period_s > 0) || !std::isfinite(p_.period_s)) {
    ThrowInvalid("period_s = " + FormatNumber(p_.period_s) + ", must be > 0");
  }
  if (p_.signal_size != 0 && p_.signal_size != 1 && p_.signal_size != n) {
    ThrowInvalid("signal_size = " + std::to_string(p_.signal_size) + ", must be 0, 1 or " +
                 std::to_string(n));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (!std::isfinite(p_.gain[i])) ThrowInvalid("gain" + at + " is not finite");
    if (!(p_.lower[i] <= p_.upper[i])) {
      ThrowInvalid("lower" + at + " = " + FormatNumber(p_.lower[i]) + " > upper" + at + " = " +
                   FormatNumber(p_.upper[i]));
    }
    if (!(p_.initial[i] >= p_.lower[i] && p_.initial[i] <= p_.upper[i])) {
      ThrowInvalid("initial" + at + " = " + FormatNumber(p_.initial[i]) + " is outside [" +
                   FormatNumber(p_.lower[i]) + ", " + FormatNumber(p_.upper[i]) + "]");
    }
  }
  regressor_ = DeclareInputPort("regressor", static_cast<int>(n)).index();
  if (p_.signal_size > 0) signal_ = DeclareInputPort("signal", p_.signal_size).index();
  DeclareOutputPort("estimate", static_cast<int>(n), &ProjectionAdaptation::CalcEstimate,
                    DirectFeedthrough::None());
  DeclareDiscreteState(p_.initial, IndexedNames({"estimate"}, static_cast<int>(p_.initial.size())));
  DeclarePeriodicDiscreteUpdate(p_.period_s, 0.0, &ProjectionAdaptation::Step);
}

void ProjectionAdaptation::Step(const LeafContext& c, VectorRef next) const {
  const double* theta = c.discrete_state().data();
  const double* regressor = c.input(regressor_).data();
  const double* gain = p_.gain.data();
  const double* lower = p_.lower.data();
  const double* upper = p_.upper.data();
  const Eigen::Index n = next.size();
  // signal: none, one value for all elements, or one per element (stride 0 or 1)
  const double one = 1.0;
  const double* signal = p_.signal_size == 0 ? &one : c.input(signal_).data();
  const Eigen::Index stride = p_.signal_size > 1 ? 1 : 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double rate = gain[i] * regressor[i] * signal[i * stride];
    next[i] = std::clamp(theta[i] + p_.period_s * rate, lower[i], upper[i]);  // eq. (59)
  }
}

}  // namespace blocksim
