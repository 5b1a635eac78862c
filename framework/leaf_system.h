#pragma once
// LeafSystem: what a block author subclasses. The constructor declares ports, states and
// periodic events (a few lines, like a data sheet); the rest of the class is the maths.
//
//   class Doubler : public LeafSystem {
//    public:
//     Doubler() : LeafSystem("doubler") {
//       u_ = DeclareInputPort("u", 1).index();  // keep what the declaration returns
//       DeclareOutputPort("y", 1, &Doubler::CalcY, DirectFeedthrough::All());
//     }
//    private:
//     void CalcY(const LeafContext& c, VectorRef y) const { y = 2 * c.input(u_); }
//     int u_ = 0;  // input port
//   };
#include <cassert>
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "framework/leaf_context.h"
#include "framework/system.h"

namespace blocksim {

/// Which inputs an output port reads directly (not through the state). Declared precisely per
/// port, so that loops through state-only outputs are not mistaken for algebraic loops.
class DirectFeedthrough {
 public:
  static DirectFeedthrough None() { return DirectFeedthrough(false, {}); }
  static DirectFeedthrough All() { return DirectFeedthrough(true, {}); }
  static DirectFeedthrough On(std::vector<std::string> input_names) {
    return DirectFeedthrough(false, std::move(input_names));
  }
  bool all() const { return all_; }
  const std::vector<std::string>& inputs() const { return inputs_; }

 private:
  DirectFeedthrough(bool all, std::vector<std::string> inputs)
      : all_(all), inputs_(std::move(inputs)) {}
  bool all_;
  std::vector<std::string> inputs_;
};

/// Whether an output's calculation reads the time or the continuous state itself. One that does
/// not (kNo: it reads only parameters, discrete state and its inputs) is constant between events
/// when its inputs are, so the simulator computes it after each event instead of at every
/// integrator stage: a ZOH's output, a constant, a gain behind them. kYes is always safe.
enum class ReadsTimeOrState { kYes, kNo };

class LeafSystem : public System {
 public:
  using OutputCalc = std::function<void(const LeafContext&, VectorRef)>;
  using OutputMethod = void (LeafSystem::*)(const LeafContext&, VectorRef) const;
  // Methods of the derived block, called through one member-function pointer each.
  using UpdateMethod = OutputMethod;  // (context, next discrete state)
  using PublishMethod = void (LeafSystem::*)(const LeafContext&, LeafRecords&) const;

  struct PeriodicEvent {
    double period_s;
    double offset_s;
    UpdateMethod update;    // set for a discrete update
    PublishMethod publish;  // set for a publish (records only, no state change)
  };
  /// The period of an event that fires once in any run (a step, a ramp's kink): analyses do not
  /// take it for a sample of the loop.
  static constexpr double kOncePeriod_s = 1e12;

  bool is_diagram() const final { return false; }
  int num_continuous_states() const { return static_cast<int>(default_xc_.size()); }
  int num_discrete_states() const { return static_cast<int>(default_xd_.size()); }
  const Vector& default_continuous_state() const { return default_xc_; }
  const Vector& default_discrete_state() const { return default_xd_; }
  /// The name of continuous (discrete) state `i`, as declared ("q[0]"), else "xc[i]" ("xd[i]"):
  /// what analyses call a state (framework/analysis/linearize.h).
  std::string continuous_state_name(int i) const;
  std::string discrete_state_name(int i) const;

  // --- used by the framework's evaluation program -------------------------------------------
  struct OutputCalcs {  // a method of the derived block, or else a function
    OutputMethod method;
    OutputCalc function;
  };
  const OutputCalcs& output_calc(int port) const { return output_calcs_[port]; }
  void CalcLeafTimeDerivatives(const LeafContext& context, VectorRef xdot) const {
    DoCalcTimeDerivatives(context, xdot);
  }
  int num_cache_entries() const { return static_cast<int>(cache_calcs_.size()); }
  int cache_entry_size(int entry) const { return cache_sizes_[entry]; }
  void CalcCacheEntry(const LeafContext& context, int entry, VectorRef value) const {
    (this->*cache_calcs_[entry])(context, value);
  }
  /// Input indices read directly by output `port`.
  const std::vector<int>& feedthrough_inputs(int port) const { return feedthrough_[port]; }
  /// Whether output `port` reads time or continuous state itself (see ReadsTimeOrState).
  bool output_reads_time_or_state(int port) const { return reads_time_or_state_[port]; }
  const std::vector<PeriodicEvent>& periodic_events() const { return periodic_events_; }
  UpdateMethod initialization_update() const { return initialization_update_; }
  std::unique_ptr<LeafRecords> AllocateRecords() const { return DoAllocateRecords(); }
  void ReserveRecords(LeafRecords& records, std::size_t samples) const {
    DoReserveRecords(records, samples);
  }

 protected:
  explicit LeafSystem(std::string name) : System(std::move(name)) {}

  const InputPort& DeclareInputPort(std::string name, int size) {
    CheckStillDeclarable("input port '" + name + "' declared");
    return AddInputPort(std::move(name), size);
  }
  /// For the per-evaluation path of a plant block, which reads its inputs by a compile-time
  /// index (`static constexpr int kV = 0;`): declares the port and checks that it got `index`,
  /// so the constant cannot fall out of step with the declarations. A member index costs a
  /// load per read, which measured 3 % of the closed loop (docs/design_notes.md).
  const InputPort& DeclareInputPortAt(int index, std::string name, int size) {
    const InputPort& port = DeclareInputPort(std::move(name), size);
    if (port.index() != index) {
      throw std::logic_error(path() + ": input port '" + port.name() + "' got index " +
                             std::to_string(port.index()) + ", declared for " +
                             std::to_string(index));
    }
    return port;
  }
  template <class Derived>
  const OutputPort& DeclareOutputPort(std::string name, int size,
                                      void (Derived::*calc)(const LeafContext&, VectorRef) const,
                                      DirectFeedthrough feedthrough,
                                      ReadsTimeOrState reads = ReadsTimeOrState::kYes) {
    CheckOwnMethod<Derived>("output port '" + name + "'");
    return AddOutput(std::move(name), size, {static_cast<OutputMethod>(calc), nullptr},
                     std::move(feedthrough), reads);
  }
  const OutputPort& DeclareOutputPort(std::string name, int size, OutputCalc calc,
                                      DirectFeedthrough feedthrough,
                                      ReadsTimeOrState reads = ReadsTimeOrState::kYes) {
    return AddOutput(std::move(name), size, {nullptr, std::move(calc)}, std::move(feedthrough), reads);
  }


  /// A value that several outputs (or the derivatives, or an update) of this leaf share: `calc`
  /// computes it at most once per evaluation, on the first c.cache(entry). Any output that
  /// reads it must declare direct feedthrough on every input `calc` reads. Returns `entry`.
  template <class Derived>
  int DeclareCacheEntry(int size, void (Derived::*calc)(const LeafContext&, VectorRef) const) {
    CheckStillDeclarable("a cache entry declared");
    if (size <= 0) ThrowInvalid("cache entry size " + std::to_string(size) + ", must be > 0");
    CheckOwnMethod<Derived>("a cache entry");
    cache_calcs_.push_back(static_cast<OutputMethod>(calc));
    cache_sizes_.push_back(size);
    return num_cache_entries() - 1;
  }

  /// Continuous state x whose ẋ DoCalcTimeDerivatives gives; the shared integrator owns it.
  /// `names`: one per entry (IndexedNames builds them), or none.
  void DeclareContinuousState(const Vector& initial, std::vector<std::string> names = {});
  /// Discrete state changed only by discrete updates; `names` as above.
  void DeclareDiscreteState(const Vector& initial, std::vector<std::string> names = {});

  /// At t = k·period + offset (k integer) `update` computes the next discrete state of this
  /// leaf from the pre-event context; the simulator commits every leaf's update together.
  /// `next` holds the current discrete state on entry.
  template <class Derived>
  void DeclarePeriodicDiscreteUpdate(double period_s, double offset_s,
                                     void (Derived::*update)(const LeafContext&, VectorRef) const) {
    CheckOwnMethod<Derived>("a periodic discrete update");
    AddPeriodicEvent(period_s, offset_s, static_cast<UpdateMethod>(update), nullptr);
  }
  /// Once, when the simulator initializes, at the start time (pre-event semantics as above).
  template <class Derived>
  void DeclareInitializationUpdate(void (Derived::*update)(const LeafContext&, VectorRef) const) {
    CheckStillDeclarable("the initialization update declared");
    CheckOwnMethod<Derived>("the initialization update");
    initialization_update_ = static_cast<UpdateMethod>(update);
  }
  /// At t = k·period + offset `publish` may write this leaf's records (logs), nothing else.
  template <class Derived>
  void DeclarePeriodicPublish(double period_s, double offset_s,
                              void (Derived::*publish)(const LeafContext&, LeafRecords&) const) {
    CheckOwnMethod<Derived>("a periodic publish");
    AddPeriodicEvent(period_s, offset_s, nullptr, static_cast<PublishMethod>(publish));
  }

  /// ẋ; required when the leaf declares continuous state.
  virtual void DoCalcTimeDerivatives(const LeafContext& context, VectorRef xdot) const;
  /// Per-context records (for example a log); none by default.
  virtual std::unique_ptr<LeafRecords> DoAllocateRecords() const { return nullptr; }
  /// Called before a run that will publish about `samples` times, to reserve memory ahead.
  virtual void DoReserveRecords(LeafRecords& /*records*/, std::size_t /*samples*/) const {}

  /// A method of `Derived` is called on this block through a LeafSystem member pointer, which is
  /// defined only if this block is a Derived: a method of an unrelated class does not compile, one
  /// of another block class is refused here, when it is declared (a check per declaration, not
  /// per call). In a constructor, `this` is already of the constructor's class.
  template <class Derived>
  void CheckOwnMethod(const std::string& what) const {
    static_assert(std::is_base_of_v<LeafSystem, Derived>,
                  "a block's hooks must be methods of the block (a LeafSystem)");
    if (dynamic_cast<const Derived*>(this) == nullptr) {
      ThrowInvalid(what + ": the method belongs to another class (" + typeid(Derived).name() +
                   ") than this block's");
    }
  }

 private:
  const OutputPort& AddOutput(std::string name, int size, OutputCalcs calc,
                              DirectFeedthrough feedthrough, ReadsTimeOrState reads);
  std::unique_ptr<Program> Compile() const final;
  void AddPeriodicEvent(double period_s, double offset_s, UpdateMethod update, PublishMethod publish);

  std::vector<OutputCalcs> output_calcs_;
  std::vector<OutputMethod> cache_calcs_;
  std::vector<int> cache_sizes_;
  std::vector<std::vector<int>> feedthrough_;
  std::vector<bool> reads_time_or_state_;
  Vector default_xc_;
  Vector default_xd_;
  std::vector<std::string> xc_names_, xd_names_;
  std::vector<PeriodicEvent> periodic_events_;
  UpdateMethod initialization_update_ = nullptr;
};

/// {"q[0]", …, "q[n-1]", "qdot[0]", …}: `n` names per stem, indexed from 0 as fields and
/// messages index entries everywhere (q[0] is joint 1's, the log's column q1).
std::vector<std::string> IndexedNames(const std::vector<std::string>& stems, int n);

ConstVectorRef LeafContext::cache(int entry) const {
  assert(entry >= 0 && entry < static_cast<int>(slot_->caches.size()) &&
         "cache entry index out of range");
  const int k = slot_->first_cache + entry;
  const Segment& s = slot_->caches[entry];
  double* value = context_->cache_values_.data() + s.begin;
  if (context_->cache_pass_[k] != context_->pass_) {
    slot_->leaf->CalcCacheEntry(*this, entry, VectorRef(value, s.size));
    context_->cache_pass_[k] = context_->pass_;
  }
  return ConstVectorRef(value, s.size);
}

}  // namespace blocksim
