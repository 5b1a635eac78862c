#include "framework/leaf_system.h"

#include <cmath>
#include <stdexcept>

#include "framework/format.h"
#include "framework/program.h"
#include "framework/random.h"

namespace blocksim {

const OutputPort& LeafSystem::AddOutput(std::string name, int size, OutputCalcs calc,
                                        DirectFeedthrough feedthrough, ReadsTimeOrState reads) {
  CheckStillDeclarable("output port '" + name + "' declared");
  std::vector<int> inputs;
  if (feedthrough.all()) {
    for (int i = 0; i < num_input_ports(); ++i) inputs.push_back(i);
  } else {
    for (const auto& input_name : feedthrough.inputs()) {
      inputs.push_back(get_input_port(input_name).index());
    }
  }
  const OutputPort& port = AddOutputPort(std::move(name), size);
  output_calcs_.push_back(std::move(calc));
  feedthrough_.push_back(std::move(inputs));
  reads_time_or_state_.push_back(reads == ReadsTimeOrState::kYes);
  return port;
}

namespace {
std::string StateName(const std::vector<std::string>& names, int i, const char* stem) {
  return i < static_cast<int>(names.size()) ? names[i] : stem + ("[" + std::to_string(i) + "]");
}
}  // namespace

std::vector<std::string> IndexedNames(const std::vector<std::string>& stems, int n) {
  std::vector<std::string> names;
  for (const std::string& stem : stems)
    for (int j = 0; j < n; ++j) names.push_back(stem + "[" + std::to_string(j) + "]");
  return names;
}

std::string LeafSystem::continuous_state_name(int i) const { return StateName(xc_names_, i, "xc"); }
std::string LeafSystem::discrete_state_name(int i) const { return StateName(xd_names_, i, "xd"); }

void LeafSystem::DeclareContinuousState(const Vector& initial, std::vector<std::string> names) {
  CheckStillDeclarable("continuous state declared");
  if (initial.size() == 0) ThrowInvalid("DeclareContinuousState needs at least one state");
  if (default_xc_.size() != 0) ThrowInvalid("continuous state declared twice");
  if (!names.empty() && names.size() != static_cast<std::size_t>(initial.size()))
    ThrowInvalid("continuous state of size " + std::to_string(initial.size()) + " with " +
                 std::to_string(names.size()) + " names");
  default_xc_ = initial;
  xc_names_ = std::move(names);
}

void LeafSystem::DeclareDiscreteState(const Vector& initial, std::vector<std::string> names) {
  CheckStillDeclarable("discrete state declared");
  if (initial.size() == 0) ThrowInvalid("DeclareDiscreteState needs at least one state");
  if (default_xd_.size() != 0) ThrowInvalid("discrete state declared twice");
  if (!names.empty() && names.size() != static_cast<std::size_t>(initial.size()))
    ThrowInvalid("discrete state of size " + std::to_string(initial.size()) + " with " +
                 std::to_string(names.size()) + " names");
  default_xd_ = initial;
  xd_names_ = std::move(names);
}

void LeafSystem::AddPeriodicEvent(double period_s, double offset_s, UpdateMethod update,
                                  PublishMethod publish) {
  CheckStillDeclarable("a periodic event declared");
  if (!(period_s > 0) || !std::isfinite(period_s)) {
    ThrowInvalid("periodic event period_s = " + FormatNumber(period_s) + ", must be > 0");
  }
  if (!std::isfinite(offset_s)) ThrowInvalid("periodic event offset_s must be finite");
  periodic_events_.push_back({period_s, offset_s, update, publish});
}

void LeafSystem::DoCalcTimeDerivatives(const LeafContext&, VectorRef) const {
  throw std::logic_error(path() + ": declares continuous state but does not override "
                         "DoCalcTimeDerivatives");
}

std::unique_ptr<Program> LeafSystem::Compile() const {
  // A leaf alone: its inputs are the program's inputs, its outputs follow them.
  auto p = std::make_unique<Program>();
  LeafSlot slot;
  slot.leaf = this;
  slot.index = 0;
  slot.stream = StreamId(path());
  int signal = 0;
  for (int i = 0; i < num_input_ports(); ++i) {
    slot.inputs.push_back({signal, get_input_port(i).size()});
    p->inputs.push_back(slot.inputs.back());
    signal += get_input_port(i).size();
  }
  for (int i = 0; i < num_output_ports(); ++i) {
    slot.outputs.push_back({signal, get_output_port(i).size()});
    p->outputs.push_back(slot.outputs.back());
    signal += get_output_port(i).size();
    p->output_order.emplace_back(0, i);
  }
  // Nothing reads a lone leaf's outputs while it runs (its hooks read inputs and states, never
  // its outputs): the derivative, refresh and event orders stay empty; EvalOutput computes them.
  slot.xc = {0, num_continuous_states()};
  slot.xd = {0, num_discrete_states()};
  p->num_signals = signal;
  p->num_continuous = num_continuous_states();
  p->num_discrete = num_discrete_states();
  if (num_continuous_states() > 0) p->continuous_slots.push_back(0);
  for (int e = 0; e < static_cast<int>(periodic_events_.size()); ++e) {
    p->events.push_back({0, e, periodic_events_[e].period_s, periodic_events_[e].offset_s});
  }
  if (initialization_update_) p->initialization_slots.push_back(0);
  p->slots.push_back(std::move(slot));
  p->slot_of[this] = 0;
  p->Finalize();
  return p;
}

}  // namespace blocksim
