#include "framework/context.h"

#include <stdexcept>

#include "framework/leaf_context.h"
#include "framework/leaf_system.h"
#include "framework/program.h"
#include "framework/system.h"

namespace blocksim {

Context::Context(const System& system, const Program& program)
    : system_(&system), program_(&program) {
  xc_.setZero(program.num_continuous);
  xd_.setZero(program.num_discrete);
  xd_next_.setZero(program.num_discrete);
  signals_.setZero(program.num_signals);
  input_fixed_.assign(program.inputs.size(), false);
  records_.resize(program.slots.size());
  cache_values_.setZero(program.num_cache_values);
  cache_pass_.assign(program.num_cache_entries, UINT64_MAX);
  for (std::size_t s = 0; s < program.slots.size(); ++s) {
    const LeafSlot& slot = program.slots[s];
    xc_.segment(slot.xc.begin, slot.xc.size) = slot.leaf->default_continuous_state();
    xd_.segment(slot.xd.begin, slot.xd.size) = slot.leaf->default_discrete_state();
    records_[s] = slot.leaf->AllocateRecords();
  }
}

Context::~Context() = default;

std::unique_ptr<Context> Context::Clone() const {
  auto copy = std::make_unique<Context>(*system_, *program_);
  copy->time_ = time_;
  copy->xc_ = xc_;
  copy->xd_ = xd_;
  copy->signals_ = signals_;
  copy->input_fixed_ = input_fixed_;
  copy->random_seed_ = random_seed_;
  return copy;
}

ConstVectorRef Context::continuous_state(const System& leaf) const {
  const Segment& s = program_->slots[program_->SlotOf(leaf)].xc;
  return ConstVectorRef(xc_.data() + s.begin, s.size);
}
VectorRef Context::upd_continuous_state(const System& leaf) {
  const Segment& s = program_->slots[program_->SlotOf(leaf)].xc;
  return VectorRef(xc_.data() + s.begin, s.size);
}
ConstVectorRef Context::discrete_state(const System& leaf) const {
  const Segment& s = program_->slots[program_->SlotOf(leaf)].xd;
  return ConstVectorRef(xd_.data() + s.begin, s.size);
}
VectorRef Context::upd_discrete_state(const System& leaf) {
  const Segment& s = program_->slots[program_->SlotOf(leaf)].xd;
  return VectorRef(xd_.data() + s.begin, s.size);
}

void Context::SetContinuousState(const System& leaf, const Vector& x) {
  VectorRef state = upd_continuous_state(leaf);
  if (x.size() != state.size()) {
    throw std::invalid_argument(leaf.path() + ": continuous state has size " +
                                std::to_string(state.size()) + ", got " + std::to_string(x.size()));
  }
  state = x;
}

void Context::SetDiscreteState(const System& leaf, const Vector& x) {
  VectorRef state = upd_discrete_state(leaf);
  if (x.size() != state.size()) {
    throw std::invalid_argument(leaf.path() + ": discrete state has size " +
                                std::to_string(state.size()) + ", got " + std::to_string(x.size()));
  }
  state = x;
}

void Context::FixInputPort(int index, const Vector& value) {
  const InputPort& port = system_->get_input_port(index);
  if (value.size() != port.size()) {
    throw std::invalid_argument("FixInputPort: input " + port.FullName() + " has size " +
                                std::to_string(port.size()) + ", got a value of size " +
                                std::to_string(value.size()));
  }
  const Segment& s = program_->inputs[index];
  signals_.segment(s.begin, s.size) = value;
  input_fixed_[index] = true;
}

void Context::FixInputPort(const InputPort& port, const Vector& value) {
  if (&port.system() != system_) {
    throw std::invalid_argument("FixInputPort: " + port.FullName() +
                                " is not an input of the context's system " + system_->path());
  }
  FixInputPort(port.index(), value);
}

ConstVectorRef Context::fixed_input(int index) const {
  const InputPort& port = system_->get_input_port(index);  // throws naming the ports there are
  const Segment& s = program_->inputs[port.index()];
  return ConstVectorRef(signals_.data() + s.begin, s.size);
}

void Context::CheckInputsFixed() const {
  for (std::size_t i = 0; i < input_fixed_.size(); ++i) {
    if (!input_fixed_[i]) {
      throw std::logic_error("input " + system_->get_input_port(static_cast<int>(i)).FullName() +
                             " is neither connected nor fixed (Context::FixInputPort)");
    }
  }
}

const LeafRecords* Context::records(const System& leaf) const {
  return records_[program_->SlotOf(leaf)].get();
}
LeafRecords* Context::upd_records(const System& leaf) {
  return records_[program_->SlotOf(leaf)].get();
}

}  // namespace blocksim
