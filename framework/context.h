#pragma once
// Context: every run-time value of one simulation of a system — time, the concatenated
// continuous and discrete states of all its leaves, the signal buffer (inputs and outputs of
// every port, allocated once) and per-leaf records such as logs.
#include <cstdint>
#include <memory>
#include <vector>

#include "framework/types.h"

namespace blocksim {

class System;
class InputPort;
struct Program;
struct LeafRecords;

class Context {
 public:
  Context(const System& system, const Program& program);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// A new context with this one's time, states, fixed inputs and seed, and empty records (no
  /// logs): a start to simulate from without touching this one.
  std::unique_ptr<Context> Clone() const;

  const System& system() const { return *system_; }
  double time() const { return time_; }
  void set_time(double t) { time_ = t; }

  /// The whole concatenated state, in leaf order.
  const Vector& continuous_state() const { return xc_; }
  Vector& upd_continuous_state() { return xc_; }
  const Vector& discrete_state() const { return xd_; }
  Vector& upd_discrete_state() { return xd_; }

  /// One leaf's part of the state; `leaf` must be a leaf of this context's system.
  ConstVectorRef continuous_state(const System& leaf) const;
  VectorRef upd_continuous_state(const System& leaf);
  ConstVectorRef discrete_state(const System& leaf) const;
  VectorRef upd_discrete_state(const System& leaf);
  void SetContinuousState(const System& leaf, const Vector& x);
  void SetDiscreteState(const System& leaf, const Vector& x);

  /// Gives a value to an input port of the context's own system (one not driven by a wire).
  void FixInputPort(int index, const Vector& value);
  void FixInputPort(const InputPort& port, const Vector& value);
  /// The value input `index` of the system was fixed to (zeros if it was not).
  ConstVectorRef fixed_input(int index) const;
  /// Throws naming the first input port of the system that has no fixed value.
  void CheckInputsFixed() const;

  /// The seed every random block of this context derives its stream from (with its path in the
  /// diagram): the same seed gives the same run, on any thread. 0 unless set; set it before the
  /// first AdvanceTo, which draws the first samples.
  void SetRandomSeed(std::uint64_t seed) { random_seed_ = seed; }
  std::uint64_t random_seed() const { return random_seed_; }

  /// A leaf's records (nullptr when it keeps none).
  const LeafRecords* records(const System& leaf) const;
  LeafRecords* upd_records(const System& leaf);

 private:
  friend class LeafContext;
  friend struct Program;
  friend class Simulator;
  friend class System;

  const System* system_;
  const Program* program_;
  double time_ = 0.0;
  Vector xc_;
  Vector xd_;
  Vector xd_next_;  // scratch for discrete updates: all are computed, then committed
  Vector signals_;
  std::vector<bool> input_fixed_;
  std::vector<std::unique_ptr<LeafRecords>> records_;  // per slot
  // Cache entries (LeafSystem::DeclareCacheEntry): a value is current while its pass equals
  // pass_, which every computation of outputs advances. Mutable: a cache is not a value of the
  // context, only a memo of one.
  mutable Vector cache_values_;
  mutable std::vector<std::uint64_t> cache_pass_;  // per entry; UINT64_MAX: never computed
  std::uint64_t pass_ = 0;
  std::uint64_t random_seed_ = 0;
};

}  // namespace blocksim
