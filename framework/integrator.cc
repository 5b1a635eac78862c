#include "framework/integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/format.h"

namespace blocksim {

Rk4Integrator::Rk4Integrator(double step_s) : step_(step_s) {
  if (!(step_s > 0) || !std::isfinite(step_s)) {
    throw std::invalid_argument("Rk4Integrator: step_s = " + FormatNumber(step_s) +
                                ", must be > 0");
  }
}

// Inner loop: every continuous state of the diagram passes through here 4 times a step.
void Rk4Integrator::Integrate(OdeRhs& f, double t0, double t1, Vector& x) {
  const auto n_state = x.size();
  if (k1_.size() != n_state) {
    for (Vector* v : {&k1_, &k2_, &k3_, &k4_, &stage_}) v->resize(n_state);
  }
  const double span = t1 - t0;
  // 1e-9 slack: an interval of 10.000000001 steps is 10 steps, not 11.
  const double steps = std::ceil(span / step_ - 1e-9);
  // The step count is an int64 (and exact below 2^53 as a double): an interval that needs more
  // steps than that is refused, not taken as one giant step.
  constexpr double kMaxSteps = 9007199254740992.0;  // 2^53
  if (!(steps <= kMaxSteps)) {
    throw std::invalid_argument("Rk4Integrator: the interval [" + FormatNumber(t0) + ", " +
                                FormatNumber(t1) + "] s is " + FormatNumber(steps) + " steps of " +
                                FormatNumber(step_) + " s, more than the 2^53 = 9.0e15 steps " +
                                "one call can count");
  }
  const auto n = std::max<std::int64_t>(1, static_cast<std::int64_t>(steps));
  const double h = span / static_cast<double>(n);
  // Plain loops over the state: Eigen's dynamic-size expressions add a vector prologue and
  // remainder per expression, which for the paper's 8 states cost as much as the arithmetic.
  const Eigen::Index size = n_state;
  Vector* buffer = f.stage_buffer();
  Vector& stage_vector = buffer != nullptr && buffer->size() == n_state ? *buffer : stage_;
  double* xs = x.data();
  double* stage = stage_vector.data();
  const double *k1 = k1_.data(), *k2 = k2_.data(), *k3 = k3_.data(), *k4 = k4_.data();
  for (std::int64_t i = 0; i < n; ++i) {
    const double t = (i == 0) ? t0 : t0 + span * static_cast<double>(i) / static_cast<double>(n);
    f(t, x, k1_);
    for (Eigen::Index j = 0; j < size; ++j) stage[j] = xs[j] + (0.5 * h) * k1[j];
    f(t + 0.5 * h, stage_vector, k2_);
    for (Eigen::Index j = 0; j < size; ++j) stage[j] = xs[j] + (0.5 * h) * k2[j];
    f(t + 0.5 * h, stage_vector, k3_);
    for (Eigen::Index j = 0; j < size; ++j) stage[j] = xs[j] + h * k3[j];
    f(t + h, stage_vector, k4_);
    bool finite = true;
    for (Eigen::Index j = 0; j < size; ++j) {  // x ← x + h/6 (k1 + 2k2 + 2k3 + k4)
      xs[j] += (h / 6.0) * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
      finite &= std::isfinite(xs[j]);
    }
    stats_.derivative_evaluations += 4;
    ++stats_.steps;
    if (!finite) throw NonFiniteStateError(t + h, x);
  }
}

Rk45Integrator::Rk45Integrator(Rk45Settings settings) : s_(settings), h_(settings.initial_step_s) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("Rk45Integrator: " + what);
  };
  // A tolerance must be finite: 1e309 parses as infinity, which would accept any step.
  require(s_.rtol > 0 && std::isfinite(s_.rtol),
          "rtol = " + FormatNumber(s_.rtol) + ", must be > 0 and finite");
  // Below a hundred ulps no step can meet it: the step would shrink to the minimum and stop.
  constexpr double kMinRtol = 100 * std::numeric_limits<double>::epsilon();
  require(s_.rtol >= kMinRtol, "rtol = " + FormatNumber(s_.rtol) + " is below 100 eps = " +
                                   FormatNumber(kMinRtol) + ", more than doubles can resolve");
  require(s_.atol > 0 && std::isfinite(s_.atol),
          "atol = " + FormatNumber(s_.atol) + ", must be > 0 and finite");
  require(s_.min_step_s > 0, "min_step_s must be > 0");
  require(s_.max_step_s >= s_.min_step_s, "max_step_s must be >= min_step_s");
  require(s_.initial_step_s > 0, "initial_step_s must be > 0");
}

namespace {
// Dormand–Prince 5(4) tableau.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                 b6 = 11.0 / 84;
// e = b (5th order) − b* (4th order)
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
}  // namespace

void Rk45Integrator::Integrate(OdeRhs& f, double t0, double t1, Vector& x) {
  const auto n_state = x.size();
  if (stage_.size() != n_state) {
    for (Vector& k : k_) k.resize(n_state);
    stage_.resize(n_state);
    x5_.resize(n_state);
    err_.resize(n_state);
  }
  double t = t0;
  f(t, x, k_[0]);  // restart: the right-hand side may jump at an event
  if (std::isfinite(h_opening_)) h_ = h_opening_;
  bool opening = true;
  ++stats_.derivative_evaluations;
  if (!k_[0].allFinite()) throw NonFiniteStateError(t, x);
  while (t < t1) {
    const double remaining = t1 - t;
    const bool last = h_ >= remaining * (1 - 1e-12);
    const double h = last ? remaining : h_;
    stage_ = x + h * a21 * k_[0];
    f(t + c2 * h, stage_, k_[1]);
    stage_ = x + h * (a31 * k_[0] + a32 * k_[1]);
    f(t + c3 * h, stage_, k_[2]);
    stage_ = x + h * (a41 * k_[0] + a42 * k_[1] + a43 * k_[2]);
    f(t + c4 * h, stage_, k_[3]);
    stage_ = x + h * (a51 * k_[0] + a52 * k_[1] + a53 * k_[2] + a54 * k_[3]);
    f(t + c5 * h, stage_, k_[4]);
    stage_ = x + h * (a61 * k_[0] + a62 * k_[1] + a63 * k_[2] + a64 * k_[3] + a65 * k_[4]);
    f(t + h, stage_, k_[5]);
    x5_ = x + h * (b1 * k_[0] + b3 * k_[2] + b4 * k_[3] + b5 * k_[4] + b6 * k_[5]);
    f(t + h, x5_, k_[6]);
    stats_.derivative_evaluations += 6;
    err_ = h * (e1 * k_[0] + e3 * k_[2] + e4 * k_[3] + e5 * k_[4] + e6 * k_[5] + e7 * k_[6]);
    // RMS of the error scaled by atol + rtol·|x|.
    double sum = 0;
    for (Eigen::Index i = 0; i < n_state; ++i) {
      const double scale = s_.atol + s_.rtol * std::max(std::abs(x[i]), std::abs(x5_[i]));
      const double r = err_[i] / scale;
      sum += r * r;
    }
    const double norm = n_state > 0 ? std::sqrt(sum / static_cast<double>(n_state)) : 0.0;
    const double factor =
        std::isfinite(norm) ? std::clamp(0.9 * std::pow(std::max(norm, 1e-10), -0.2), 0.2, 5.0) : 0.2;
    if (std::isfinite(norm) && norm <= 1.0) {
      t = last ? t1 : t + h;
      x.swap(x5_);
      k_[0].swap(k_[6]);  // FSAL: the last stage is the next step's first
      ++stats_.steps;
      if (!x.allFinite()) throw NonFiniteStateError(t, x);
      // A step shortened to land on t1 says little about the next: keep the larger proposal.
      h_ = std::min(s_.max_step_s, last ? std::max(h_, h * factor) : h * factor);
      if (opening) h_opening_ = h_;
      opening = false;
    } else {
      ++stats_.rejected_steps;
      h_ = h * factor;
      if (h_ < s_.min_step_s) {
        if (!std::isfinite(norm)) throw NonFiniteStateError(t + h, x5_.allFinite() ? x : x5_);
        throw StepTooSmallError(t, h_);
      }
    }
  }
}

}  // namespace blocksim
