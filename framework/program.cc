#include "framework/program.h"

#include <algorithm>
#include <stdexcept>

#include "framework/context.h"
#include "framework/leaf_context.h"
#include "framework/leaf_system.h"

namespace blocksim {

// Hot path: every derivative evaluation computes its outputs through here. Each call starts a
// new evaluation pass: the time, states or inputs may have changed, so cache entries are stale.
void Program::CalcOutputsIn(const std::vector<OutputCall>& calls, Context& context) {
  ++context.pass_;
  double* signals = context.signals_.data();
  for (const OutputCall& call : calls) {
    // The views are built in the call expressions: a named copy costs a store-forwarding stall.
    if (call.method) {
      (call.leaf->*call.method)(LeafContext(context, *call.slot),
                                VectorRef(signals + call.out.begin, call.out.size));
    } else {
      (*call.function)(LeafContext(context, *call.slot), VectorRef(signals + call.out.begin, call.out.size));
    }
  }
}

void Program::CalcOutputs(Context& context) const { CalcOutputsIn(output_calls_, context); }

void Program::CalcEventOutputs(Context& context) const { CalcOutputsIn(event_calls_, context); }

void Program::RefreshSampledOutputs(Context& context) const { CalcOutputsIn(refresh_calls_, context); }

// Hot path: outputs, then ẋ of every leaf with continuous state.
void Program::CalcDerivatives(Context& context, double* xdot) const {
  CalcOutputsIn(derivative_calls_, context);
  for (int s : continuous_slots) {
    const LeafSlot& slot = slots[s];
    slot.leaf->CalcLeafTimeDerivatives(LeafContext(context, slot),
                                   VectorRef(xdot + slot.xc.begin, slot.xc.size));
  }
}

std::vector<OutputCall> Program::Resolve(const std::vector<std::pair<int, int>>& order) const {
  std::vector<OutputCall> calls;
  for (const auto& [s, port] : order) {
    const LeafSystem::OutputCalcs& calc = slots[s].leaf->output_calc(port);
    calls.push_back({slots[s].leaf, &slots[s], calc.method, calc.method ? nullptr : &calc.function,
                     slots[s].outputs[port]});
  }
  return calls;
}

void Program::Finalize() {
  output_calls_ = Resolve(output_order);
  event_calls_ = Resolve(event_order);
  refresh_calls_ = Resolve(refresh_order);
  derivative_calls_ = Resolve(derivative_order);
  for (LeafSlot& slot : slots) {
    slot.first_cache = num_cache_entries;
    for (int k = 0; k < slot.leaf->num_cache_entries(); ++k) {
      slot.caches.push_back({num_cache_values, slot.leaf->cache_entry_size(k)});
      num_cache_values += slot.leaf->cache_entry_size(k);
    }
    num_cache_entries += slot.leaf->num_cache_entries();
  }
}

int Program::SlotOf(const System& leaf) const {
  auto it = slot_of.find(&leaf);
  if (it == slot_of.end()) {
    throw std::invalid_argument(leaf.path() + " is not a leaf of this context's system");
  }
  return it->second;
}

int Program::SlotOfContinuousIndex(int i) const {
  for (std::size_t s = 0; s < slots.size(); ++s) {
    const Segment& x = slots[s].xc;
    if (i >= x.begin && i < x.begin + x.size) return static_cast<int>(s);
  }
  return -1;
}

}  // namespace blocksim
