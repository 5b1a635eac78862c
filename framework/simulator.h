#pragma once
// Simulator: advances a system's context through time. One integrator advances the
// concatenated continuous state of every leaf; the simulator stops exactly on every periodic
// event time t = k·period + offset (k an integer, never an accumulated sum), computes every
// due publish and discrete update from the pre-event context, commits the updates together,
// and restarts the integrator. Events at the current time are handled first thing in
// AdvanceTo, so AdvanceTo(a); AdvanceTo(b) equals AdvanceTo(b).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/context.h"
#include "framework/integrator.h"
#include "framework/system.h"

namespace blocksim {

enum class IntegrationScheme { kRk4, kRk45 };
/// Their names: "rk4", "rk45".
const NameTable<IntegrationScheme>& IntegrationSchemeNames();
/// The scheme named `name`; anything else throws listing the valid names.
IntegrationScheme ParseIntegrationScheme(const std::string& name);
std::string ToString(IntegrationScheme scheme);

struct SimulatorConfig {
  IntegrationScheme scheme = IntegrationScheme::kRk4;
  double rk4_step_s = 1e-4;  // 10 kHz: CONTROL.md section 7's reference scheme
  Rk45Settings rk45;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("scheme", scheme, IntegrationSchemeNames());
    a->Visit("rk4_step_s", rk4_step_s, "s", Limits::Positive());
    a->Visit("rk45", rk45);
  }
};

/// Thrown when a run stops because a value became NaN/Inf or a monitor said stop.
struct SimulationError : std::runtime_error {
  SimulationError(const std::string& what, double time) : std::runtime_error(what), t(time) {}
  double t;
};

class Simulator {
 public:
  explicit Simulator(const System& system, SimulatorConfig config = {});
  Simulator(const System& system, std::unique_ptr<Context> context, SimulatorConfig config = {});

  const Context& get_context() const { return *context_; }
  Context& get_mutable_context() { return *context_; }

  /// Checks inputs and states and applies initialization updates; AdvanceTo calls it once.
  void Initialize();
  /// If the run stops with an exception (a SimulationError, or one a block or the monitor
  /// threw), the context holds the last time and state the run reached whole.
  void AdvanceTo(double t_final);

  /// For a context that already holds the results of the events at its time (the start of a
  /// map over one period, framework/analysis/linearize.h): the first events handled are the
  /// ones after it. Call before the first AdvanceTo.
  void SkipEventsAtStart();
  /// AdvanceTo(t_final), then the events due at t_final, which AdvanceTo leaves for the next
  /// call: the context holds their results.
  void AdvanceToAfterEvents(double t_final);

  /// Called after the events of every event time are committed (e.g. to stop on divergence by
  /// throwing). Not on the derivative hot path.
  void set_monitor(std::function<void(const Context&)> monitor) { monitor_ = std::move(monitor); }

  const IntegratorStats& integrator_stats() const { return integrator_->stats(); }
  std::int64_t num_discrete_updates() const { return num_discrete_updates_; }
  std::int64_t num_event_times() const { return num_event_times_; }

 private:
  class Rhs final : public OdeRhs {
   public:
    Rhs(const Program& program, Context& context) : program_(program), context_(context) {}
    void operator()(double t, const Vector& x, Vector& xdot) override;
    // The context's continuous state, which the derivatives read: between events it holds
    // no value of its own (the Simulator keeps x and writes it back at events and at the end).
    Vector* stage_buffer() override { return &context_.xc_; }

   private:
    const Program& program_;
    Context& context_;
  };

  // Events with the same period and offset fire together: one schedule for all of them.
  struct EventGroup {
    double period_s;
    double offset_s;
    std::vector<int> events;  // indices into Program::events
  };

  double EventTime(std::size_t group, std::int64_t k) const;
  double NextEventTime() const;
  void HandleEventsAt(double t);
  void CheckEventSchedules(double t, double t_final) const;
  void CommitDiscrete(const std::vector<int>& slots);
  [[noreturn]] void ThrowNonFinite(double t, const Vector& x);
  [[noreturn]] void ThrowStepTooSmall(const StepTooSmallError& e);

  const System& system_;
  const Program& program_;
  std::unique_ptr<Context> context_;
  SimulatorConfig config_;
  std::unique_ptr<IntegratorBase> integrator_;
  Rhs rhs_;
  Vector x_;
  Vector x_reached_;  // x at the last time the run reached whole (kept if it throws)
  std::vector<EventGroup> groups_;
  std::vector<std::int64_t> next_k_;  // per event group: the next k to fire
  double next_event_time_ = 0;        // min over groups of k·period + offset at next_k_
  std::vector<int> updated_slots_;    // scratch
  bool initialized_ = false;
  std::int64_t num_discrete_updates_ = 0;
  std::int64_t num_event_times_ = 0;
  std::function<void(const Context&)> monitor_;
};

}  // namespace blocksim
