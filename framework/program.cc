#include "framework/program.h"

#include <algorithm>
#include <stdexcept>

#include "framework/context.h"
#include "framework/leaf_context.h"
#include "framework/leaf_system.h"

namespace blocksim {

// Hot path: called for every derivative evaluation.
void Program::CalcOutputs(Context& context) const {
  double* signals = context.signals_.data();
  for (const auto& [s, port] : output_order) {
    const LeafSlot& slot = slots[s];
    const Segment& out = slot.outputs[port];
    slot.leaf->CalcOutput(LeafContext(context, slot), port, VectorRef(signals + out.begin, out.size));
  }
}

// Hot path: outputs, then ẋ of every leaf with continuous state.
void Program::CalcDerivatives(Context& context, double* xdot) const {
  double* signals = context.signals_.data();
  for (const auto& [s, port] : derivative_order) {
    const LeafSlot& slot = slots[s];
    const Segment& out = slot.outputs[port];
    slot.leaf->CalcOutput(LeafContext(context, slot), port, VectorRef(signals + out.begin, out.size));
  }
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

int Program::SlotOfDiscreteIndex(int i) const {
  for (std::size_t s = 0; s < slots.size(); ++s) {
    const Segment& x = slots[s].xd;
    if (i >= x.begin && i < x.begin + x.size) return static_cast<int>(s);
  }
  return -1;
}

}  // namespace blocksim
