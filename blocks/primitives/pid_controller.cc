#include "blocks/primitives/pid_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "blocks/primitives/sample_period.h"

namespace blocksim {

void PidGains::Validate(const std::string& who) const {
  const int n = num_channels();
  if (n == 0) throw std::invalid_argument(who + ": kp is empty: one gain per channel");
  const std::pair<const char*, const Vector*> fields[] = {
      {"kp", &kp},       {"ki", &ki},
      {"kd", &kd},       {"derivative_filter_s", &derivative_filter_s},
      {"lower", &lower}, {"upper", &upper}};
  for (const auto& [name, v] : fields) {
    if (v->size() != n) {
      throw std::invalid_argument(who + ": " + name + " has " + std::to_string(v->size()) +
                                  " entries, kp " + std::to_string(n));
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::string at = "[" + std::to_string(i) + "] = ";
    for (const auto& [name, v] : {fields[0], fields[1], fields[2]}) {
      if (!std::isfinite((*v)[i]) || (*v)[i] < 0)
        throw std::invalid_argument(who + ": " + name + at + FormatNumber((*v)[i]) +
                                    ", must be >= 0");
    }
    if (!(derivative_filter_s[i] > 0) || !std::isfinite(derivative_filter_s[i])) {
      throw std::invalid_argument(who + ": derivative_filter_s" + at +
                                  FormatNumber(derivative_filter_s[i]) + ", must be > 0");
    }
    if (std::isnan(lower[i]) || std::isnan(upper[i]) || !(lower[i] < upper[i])) {
      throw std::invalid_argument(who + ": lower" + at + FormatNumber(lower[i]) +
                                  " must be below upper" + at + FormatNumber(upper[i]));
    }
  }
}

namespace {
// Conditional integration: hold the integral while the output is saturated and the error would
// drive it further into the limit.
bool HoldIntegral(double unsaturated, double lower, double upper, double error) {
  return (unsaturated > upper && error > 0) || (unsaturated < lower && error < 0);
}
}  // namespace

PidController::PidController(const PidGains& gains, std::string name)
    : LeafSystem(std::move(name)), g_(gains), n_(gains.num_channels()) {
  g_.Validate(path());
  e_ = DeclareInputPort("e", n_).index();
  DeclareOutputPort("u", n_, &PidController::CalcU, DirectFeedthrough::All());
  DeclareContinuousState(Vector::Zero(2 * n_));
}

double PidController::Unsaturated(const LeafContext& c, int i) const {
  const auto x = c.continuous_state();
  const double e = c.input(e_)[i];
  const double d = (g_.kd[i] * e - x[n_ + i]) / g_.derivative_filter_s[i];
  return g_.kp[i] * e + x[i] + d;
}

void PidController::CalcU(const LeafContext& c, VectorRef u) const {
  for (int i = 0; i < n_; ++i) u[i] = std::clamp(Unsaturated(c, i), g_.lower[i], g_.upper[i]);
}

void PidController::DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const {
  const auto x = c.continuous_state();
  for (int i = 0; i < n_; ++i) {
    const double e = c.input(e_)[i];
    const bool hold = HoldIntegral(Unsaturated(c, i), g_.lower[i], g_.upper[i], e);
    xdot[i] = hold ? 0.0 : g_.ki[i] * e;                                    // İ = ki e
    xdot[n_ + i] = (g_.kd[i] * e - x[n_ + i]) / g_.derivative_filter_s[i];  // ẇ = D
  }
}

DiscretePidController::DiscretePidController(const PidGains& gains, double period_s,
                                             std::string name)
    : LeafSystem(std::move(name)), g_(gains), n_(gains.num_channels()), period_(period_s) {
  g_.Validate(path());
  if (const std::string problem = SamplePeriodProblem(period_s); !problem.empty())
    ThrowInvalid(problem);
  e_ = DeclareInputPort("e", n_).index();
  DeclareOutputPort("u", n_, &DiscretePidController::CalcU, DirectFeedthrough::None(),
                    ReadsTimeOrState::kNo);
  DeclareDiscreteState(Vector::Zero(4 * n_ + 1));
  DeclarePeriodicDiscreteUpdate(period_s, 0.0, &DiscretePidController::Sample);
}

void DiscretePidController::Sample(const LeafContext& c, VectorRef next) const {
  const auto x = c.discrete_state();
  const auto e = c.input(e_);
  const bool started = x[4 * n_] != 0.0;
  for (int i = 0; i < n_; ++i) {
    const double integral = x[i], tau = g_.derivative_filter_s[i];
    const double d =
        started ? (tau * x[n_ + i] + g_.kd[i] * (e[i] - x[2 * n_ + i])) / (tau + period_) : 0.0;
    const double unsaturated = g_.kp[i] * e[i] + integral + d;
    next[i] = HoldIntegral(unsaturated, g_.lower[i], g_.upper[i], e[i])
                  ? integral
                  : integral + g_.ki[i] * period_ * e[i];
    next[n_ + i] = d;
    next[2 * n_ + i] = e[i];
    next[3 * n_ + i] = std::clamp(unsaturated, g_.lower[i], g_.upper[i]);
  }
  next[4 * n_] = 1.0;
}

}  // namespace blocksim
