#pragma once
// LeafContext: a leaf's window onto the Context during a hook — its time, inputs and states.
// Two pointers; creating one costs nothing.
#include <cassert>
#include <memory>
#include <vector>

#include "framework/context.h"
#include "framework/program.h"
#include "framework/random.h"
#include "framework/types.h"

namespace blocksim {

/// Per-context mutable data a leaf keeps across a run (e.g. a log); see LeafSystem records.
struct LeafRecords {
  virtual ~LeafRecords() = default;
};

class LeafContext {
 public:
  LeafContext(const Context& context, const LeafSlot& slot) : context_(&context), slot_(&slot) {}

  double time() const { return context_->time_; }
  /// The leaf whose hook this is.
  const LeafSystem& system() const { return *slot_->leaf; }
  int num_inputs() const { return static_cast<int>(slot_->inputs.size()); }
  ConstVectorRef input(int port) const {
    assert(port >= 0 && port < static_cast<int>(slot_->inputs.size()) &&
           "input port index out of range");
    const Segment& s = slot_->inputs[port];
    return ConstVectorRef(context_->signals_.data() + s.begin, s.size);
  }
  ConstVectorRef continuous_state() const {
    return ConstVectorRef(context_->xc_.data() + slot_->xc.begin, slot_->xc.size);
  }
  ConstVectorRef discrete_state() const {
    return ConstVectorRef(context_->xd_.data() + slot_->xd.begin, slot_->xd.size);
  }
  /// This leaf's random stream in this context: the context's seed mixed with the leaf's path
  /// (framework/random.h draws samples from it).
  std::uint64_t random_stream() const {
    return Mix64(Mix64(context_->random_seed_) ^ slot_->stream);
  }
  /// This leaf's per-context records (nullptr if it keeps none): logs, or scratch space such as
  /// a multibody engine's state. Mutable, because they belong to the context, not the block.
  LeafRecords* records() const { return context_->records_[slot_->index].get(); }
  /// records() as the leaf's own record type (checked in debug builds).
  template <class Records>
  Records& records_as() const {
    assert(dynamic_cast<Records*>(records()) != nullptr && "records of another type");
    return *static_cast<Records*>(records());
  }
  /// The value of cache entry `entry` of this leaf (see LeafSystem::DeclareCacheEntry), computed
  /// now if this evaluation has not computed it yet.
  inline ConstVectorRef cache(int entry) const;

 private:
  const Context* context_;
  const LeafSlot* slot_;
};

}  // namespace blocksim
