#pragma once
// Integrators advance the concatenated continuous state x of a whole diagram from t0 to t1
// exactly. They sit behind one interface; the Simulator calls them between events.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "framework/fields.h"
#include "framework/types.h"

namespace blocksim {

/// ẋ = f(t, x). Implementations write ẋ into `xdot`, which has x's size.
class OdeRhs {
 public:
  virtual ~OdeRhs() = default;
  virtual void operator()(double t, const Vector& x, Vector& xdot) = 0;
  /// Where f reads x from, if it keeps its own copy (nullptr otherwise): an integrator may
  /// build its stages there, so that f need not copy them in. Its contents are scratch.
  virtual Vector* stage_buffer() { return nullptr; }
};

struct IntegratorStats {
  std::int64_t steps = 0;             // accepted steps
  std::int64_t rejected_steps = 0;    // error-controlled steps retried
  std::int64_t derivative_evaluations = 0;
};

/// Thrown by an integrator when a state it computed is NaN/Inf; the Simulator names the block.
struct NonFiniteStateError : std::runtime_error {
  NonFiniteStateError(double time, Vector state)
      : std::runtime_error("non-finite state"), t(time), x(std::move(state)) {}
  double t;
  Vector x;  // the state (or stage) that went bad, or whose derivative did
};

/// Thrown when error control asks for a step below the minimum; the Simulator names the block.
struct StepTooSmallError : std::runtime_error {
  StepTooSmallError(double time, double step)
      : std::runtime_error("step size below minimum"), t(time), h(step) {}
  double t;
  double h;
};

class IntegratorBase {
 public:
  virtual ~IntegratorBase() = default;
  /// Advances x from t0 to t1 (t1 > t0), landing exactly on t1. The right-hand side may be
  /// discontinuous at t0 (an event just happened): integrators restart their derivative there.
  virtual void Integrate(OdeRhs& f, double t0, double t1, Vector& x) = 0;
  const IntegratorStats& stats() const { return stats_; }
  virtual std::string name() const = 0;

 protected:
  IntegratorStats stats_;
};

/// Classical fixed-step RK4. An interval [t0, t1] is cut into n = ceil((t1 − t0)/h) equal
/// steps, so that the steps land exactly on t1 even when h does not divide it.
class Rk4Integrator final : public IntegratorBase {
 public:
  explicit Rk4Integrator(double step_s);
  void Integrate(OdeRhs& f, double t0, double t1, Vector& x) override;
  std::string name() const override { return "rk4"; }

 private:
  double step_;
  Vector k1_, k2_, k3_, k4_, stage_;
};

struct Rk45Settings {
  double rtol = 1e-8;
  double atol = 1e-10;
  double min_step_s = 1e-14;
  double max_step_s = 0.1;
  double initial_step_s = 1e-4;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rtol", rtol, "-", Limits::Positive());
    a->Visit("atol", atol, "-", Limits::Positive());
    a->Visit("min_step_s", min_step_s, "s", Limits::Positive());
    a->Visit("max_step_s", max_step_s, "s", Limits::Positive());
    a->Visit("initial_step_s", initial_step_s, "s", Limits::Positive());
  }
};

/// Dormand–Prince 5(4) with error control (5th-order solution, embedded 4th-order error
/// estimate, FSAL). The step size survives event restarts: only the derivative at the start
/// of each interval is re-evaluated, and an interval opens with the step that followed the
/// last opening (events such as a ZOH's jump start similar transients each time).
class Rk45Integrator final : public IntegratorBase {
 public:
  explicit Rk45Integrator(Rk45Settings settings = {});
  void Integrate(OdeRhs& f, double t0, double t1, Vector& x) override;
  std::string name() const override { return "rk45"; }

 private:
  Rk45Settings s_;
  double h_;  // next step size proposal
  // The proposal after the first step of the last interval: an interval opens with the
  // transient its event started (a ZOH's jump), like the one before, not like the calm end of
  // the last interval, where h_ has grown. NaN until the first interval.
  double h_opening_ = std::numeric_limits<double>::quiet_NaN();
  Vector k_[7];
  Vector stage_, x5_, err_;
};

}  // namespace blocksim
