#include "framework/program.h"

#include <algorithm>
#include <stdexcept>

#include "framework/context.h"
#include "framework/leaf_context.h"
#include "framework/leaf_system.h"

namespace blocksim {

// Hot path: every derivative evaluation computes its outputs through here. Each call starts a
// new evaluation pass: the time, states or inputs may have changed, so cache entries are stale.
void Program::CalcOutputsIn(const std::vector<std::pair<int, int>>& order, Context& context) const {
  ++context.pass_;
  double* signals = context.signals_.data();
  for (const auto& [s, port] : order) {
    const LeafSlot& slot = slots[s];
    const Segment& out = slot.outputs[port];
    slot.leaf->CalcOutput(LeafContext(context, slot), port, VectorRef(signals + out.begin, out.size));
  }
}

void Program::CalcOutputs(Context& context) const { CalcOutputsIn(output_order, context); }

void Program::CalcEventOutputs(Context& context) const { CalcOutputsIn(event_order, context); }

void Program::RefreshSampledOutputs(Context& context) const { CalcOutputsIn(refresh_order, context); }

// Hot path: outputs, then ẋ of every leaf with continuous state.
void Program::CalcDerivatives(Context& context, double* xdot) const {
  CalcOutputsIn(derivative_order, context);
  for (int s : continuous_slots) {
    const LeafSlot& slot = slots[s];
    slot.leaf->CalcLeafTimeDerivatives(LeafContext(context, slot),
                                   VectorRef(xdot + slot.xc.begin, slot.xc.size));
  }
}

void Program::LayOutCaches() {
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
