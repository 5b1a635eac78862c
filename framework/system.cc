#include "framework/system.h"

#include <stdexcept>

#include "framework/context.h"
#include "framework/diagram.h"
#include "framework/graphviz.h"
#include "framework/leaf_context.h"
#include "framework/leaf_system.h"
#include "framework/program.h"

namespace blocksim {

namespace {
template <class Port>
std::string ListNames(const std::vector<std::unique_ptr<Port>>& ports) {
  std::string names;
  for (const auto& p : ports) names += (names.empty() ? "" : ", ") + p->name();
  return names.empty() ? "(none)" : names;
}
}  // namespace

std::string Port::FullName() const { return system_->path() + "." + name_; }

System::System(std::string name) : name_(std::move(name)) {
  if (name_.empty()) throw std::invalid_argument("a system needs a non-empty name");
}

System::~System() = default;

void System::set_name(std::string name) {
  if (name.empty()) throw std::invalid_argument(path() + ": a system needs a non-empty name");
  if (parent_ != nullptr) {
    throw std::logic_error(path() + ": cannot be renamed after it became part of a diagram");
  }
  name_ = std::move(name);
}

std::string System::path() const {
  return parent_ == nullptr ? name_ : parent_->path() + "/" + name_;
}

void System::ThrowInvalid(const std::string& what) const {
  throw std::invalid_argument(path() + ": " + what);
}

void System::CheckStillDeclarable(const std::string& what) const {
  if (added_to_builder_ || program_ != nullptr) {
    throw std::logic_error(path() + ": " + what + " after the system " +
                           (added_to_builder_ ? "joined a diagram" : "made a context") +
                           " (declare every port, state and event in its constructor)");
  }
}

const InputPort& System::get_input_port(int index) const {
  if (index < 0 || index >= num_input_ports()) {
    ThrowInvalid("has no input port " + std::to_string(index) + " (it has " +
                 std::to_string(num_input_ports()) + ": " + ListNames(inputs_) + ")");
  }
  return *inputs_[index];
}

const OutputPort& System::get_output_port(int index) const {
  if (index < 0 || index >= num_output_ports()) {
    ThrowInvalid("has no output port " + std::to_string(index) + " (it has " +
                 std::to_string(num_output_ports()) + ": " + ListNames(outputs_) + ")");
  }
  return *outputs_[index];
}

const InputPort& System::get_input_port(std::string_view name) const {
  for (const auto& p : inputs_)
    if (p->name() == name) return *p;
  ThrowInvalid("has no input port '" + std::string(name) + "' (its inputs: " + ListNames(inputs_) +
               ")");
}

const OutputPort& System::get_output_port(std::string_view name) const {
  for (const auto& p : outputs_)
    if (p->name() == name) return *p;
  ThrowInvalid("has no output port '" + std::string(name) +
               "' (its outputs: " + ListNames(outputs_) + ")");
}

void System::CheckPortName(const std::string& name, int size) const {
  if (name.empty()) ThrowInvalid("a port needs a non-empty name");
  if (size <= 0) ThrowInvalid("port '" + name + "' has size " + std::to_string(size) + ", must be > 0");
  for (const auto& p : inputs_)
    if (p->name() == name) ThrowInvalid("duplicate port name '" + name + "'");
  for (const auto& p : outputs_)
    if (p->name() == name) ThrowInvalid("duplicate port name '" + name + "'");
}

const InputPort& System::AddInputPort(std::string name, int size) {
  CheckPortName(name, size);
  inputs_.push_back(std::make_unique<InputPort>(this, num_input_ports(), std::move(name), size));
  return *inputs_.back();
}

const OutputPort& System::AddOutputPort(std::string name, int size) {
  CheckPortName(name, size);
  outputs_.push_back(std::make_unique<OutputPort>(this, num_output_ports(), std::move(name), size));
  return *outputs_.back();
}

const Program& System::program() const {
  std::call_once(compile_once_, [this] { program_ = Compile(); });
  return *program_;
}

std::unique_ptr<Context> System::CreateDefaultContext() const {
  return std::make_unique<Context>(*this, program());
}

ConstVectorRef System::EvalOutput(Context& context, const OutputPort& port) const {
  if (&context.system() != this)
    ThrowInvalid("EvalOutput: the context belongs to " + context.system().path());
  const Program& p = program();
  // The segment of the port: one of this system's outputs, or one of a system inside it (a
  // subdiagram's output is its leaf's).
  const Segment* s = nullptr;
  if (&port.system() == this) {
    s = &p.outputs[port.index()];
  } else {
    const OutputPort* leaf_port = &port;
    while (leaf_port->system().is_diagram()) {
      leaf_port =
          &static_cast<const Diagram&>(leaf_port->system()).GetExportedOutput(leaf_port->index());
    }
    const auto slot = p.slot_of.find(&leaf_port->system());
    if (slot == p.slot_of.end()) {
      ThrowInvalid("EvalOutput: port " + port.FullName() +
                   " is not an output of this system or of one inside it");
    }
    s = &p.slots[slot->second].outputs[leaf_port->index()];
  }
  context.CheckInputsFixed();
  p.CalcOutputs(context);
  return ConstVectorRef(context.signals_.data() + s->begin, s->size);
}

ConstVectorRef System::EvalOutput(Context& context, std::string_view port_name) const {
  return EvalOutput(context, get_output_port(port_name));
}

void System::CalcTimeDerivatives(Context& context, Vector* derivatives) const {
  if (&context.system() != this) {
    ThrowInvalid("CalcTimeDerivatives: the context belongs to " + context.system().path());
  }
  context.CheckInputsFixed();
  const Program& p = program();
  derivatives->resize(p.num_continuous);
  p.RefreshSampledOutputs(context);  // the context may have been edited since the last event
  p.CalcDerivatives(context, derivatives->data());
}

void System::CalcDiscreteUpdate(Context& context, Vector* next) const {
  if (&context.system() != this) {
    ThrowInvalid("CalcDiscreteUpdate: the context belongs to " + context.system().path());
  }
  context.CheckInputsFixed();
  const Program& p = program();
  p.RefreshSampledOutputs(context);
  p.CalcEventOutputs(context);
  *next = context.xd_;
  for (const ScheduledEvent& ev : p.events) {
    const LeafSlot& slot = p.slots[ev.slot];
    const auto& event = slot.leaf->periodic_events()[ev.event];
    if (!event.update) continue;
    (slot.leaf->*event.update)(LeafContext(context, slot),
                               VectorRef(next->data() + slot.xd.begin, slot.xd.size));
  }
}

std::string System::GetGraphvizString() const { return MakeGraphviz(*this); }

}  // namespace blocksim
