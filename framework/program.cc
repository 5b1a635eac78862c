#include "framework/program.h"

#include <algorithm>
#include <stdexcept>

#include "framework/context.h"
#include "framework/leaf_context.h"
#include "framework/leaf_system.h"

namespace blocksim {

namespace {
// Hot path: every derivative evaluation computes its outputs through here.
void CalcOutputsIn(const Program& p, const std::vector<std::pair<int, int>>& order, Context& context,
                   double* signals) {
  for (const auto& [s, port] : order) {
    const LeafSlot& slot = p.slots[s];
    const Segment& out = slot.outputs[port];
    slot.leaf->CalcOutput(LeafContext(context, slot), port, VectorRef(signals + out.begin, out.size));
  }
}
}  // namespace

double* Program::Signals(Context& context) { return context.signals_.data(); }

void Program::CalcOutputs(Context& context) const {
  CalcOutputsIn(*this, output_order, context, Signals(context));
}

void Program::RefreshSampledOutputs(Context& context) const {
  CalcOutputsIn(*this, refresh_order, context, Signals(context));
}

// Hot path: outputs, then ẋ of every leaf with continuous state.
void Program::CalcDerivatives(Context& context, double* xdot) const {
  CalcOutputsIn(*this, derivative_order, context, Signals(context));
  for (int s : continuous_slots) {
    const LeafSlot& slot = slots[s];
    slot.leaf->CalcLeafTimeDerivatives(LeafContext(context, slot),
                                   VectorRef(xdot + slot.xc.begin, slot.xc.size));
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
