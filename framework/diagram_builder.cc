#include "framework/diagram_builder.h"

#include <set>
#include <stdexcept>

namespace blocksim {

void DiagramBuilder::CheckNotBuilt() const {
  if (built_) throw std::logic_error("DiagramBuilder '" + name_ + "': already built");
}

void DiagramBuilder::Add(std::shared_ptr<System> system) {
  CheckNotBuilt();
  if (system == nullptr) throw std::invalid_argument("DiagramBuilder '" + name_ + "': AddSystem(nullptr)");
  if (system->parent() != nullptr) {
    throw std::invalid_argument("DiagramBuilder '" + name_ + "': " + system->path() +
                                " already belongs to a diagram");
  }
  if (system->added_to_builder_) {
    throw std::invalid_argument("DiagramBuilder '" + name_ + "': system '" + system->name() +
                                "' was already added to a DiagramBuilder; a system belongs to one "
                                "diagram (make another block)");
  }
  system->added_to_builder_ = true;
  systems_.push_back(std::move(system));
}

void DiagramBuilder::CheckOwned(const System& system, const std::string& what) const {
  for (const auto& s : systems_)
    if (s.get() == &system) return;
  throw std::invalid_argument("DiagramBuilder '" + name_ + "': " + what + " belongs to system '" +
                              system.path() + "', which was not added to this builder");
}

void DiagramBuilder::Connect(const OutputPort& output, const InputPort& input) {
  CheckNotBuilt();
  CheckOwned(output.system(), "output port " + output.FullName());
  CheckOwned(input.system(), "input port " + input.FullName());
  if (output.size() != input.size()) {
    throw std::invalid_argument("DiagramBuilder '" + name_ + "': cannot connect output " +
                                output.FullName() + " (size " + std::to_string(output.size()) +
                                ") to input " + input.FullName() + " (size " +
                                std::to_string(input.size()) + ")");
  }
  if (auto it = connections_.find(&input); it != connections_.end()) {
    throw std::invalid_argument("DiagramBuilder '" + name_ + "': input " + input.FullName() +
                                " is already connected to " + it->second->FullName() +
                                "; cannot also connect " + output.FullName());
  }
  if (exporting_input_.count(&input)) {
    throw std::invalid_argument("DiagramBuilder '" + name_ + "': input " + input.FullName() +
                                " is exported; cannot also connect " + output.FullName());
  }
  connections_[&input] = &output;
}

int DiagramBuilder::ExportInput(const InputPort& input, std::string name) {
  CheckNotBuilt();
  CheckOwned(input.system(), "input port " + input.FullName());
  if (name.empty()) name = input.name();
  if (auto it = connections_.find(&input); it != connections_.end()) {
    throw std::invalid_argument("DiagramBuilder '" + name_ + "': input " + input.FullName() +
                                " is already connected to " + it->second->FullName() +
                                "; cannot also export it");
  }
  if (exporting_input_.count(&input)) {
    throw std::invalid_argument("DiagramBuilder '" + name_ + "': input " + input.FullName() +
                                " is exported twice");
  }
  for (int i = 0; i < static_cast<int>(exported_inputs_.size()); ++i) {
    ExportedInput& e = exported_inputs_[i];
    if (e.name != name) continue;
    if (e.size != input.size()) {
      throw std::invalid_argument("DiagramBuilder '" + name_ + "': exported input '" + name +
                                  "' has size " + std::to_string(e.size) + " but " +
                                  input.FullName() + " has size " + std::to_string(input.size()));
    }
    e.targets.push_back(&input);
    exporting_input_[&input] = i;
    return i;
  }
  exported_inputs_.push_back({name, input.size(), {&input}});
  const int index = static_cast<int>(exported_inputs_.size()) - 1;
  exporting_input_[&input] = index;
  return index;
}

int DiagramBuilder::ExportOutput(const OutputPort& output, std::string name) {
  CheckNotBuilt();
  CheckOwned(output.system(), "output port " + output.FullName());
  if (name.empty()) name = output.name();
  for (const auto& [existing, port] : exported_outputs_) {
    if (existing == name) {
      throw std::invalid_argument("DiagramBuilder '" + name_ + "': output name '" + name +
                                  "' exported twice (" + port->FullName() + " and " +
                                  output.FullName() + ")");
    }
  }
  exported_outputs_.emplace_back(name, &output);
  return static_cast<int>(exported_outputs_.size()) - 1;
}

std::unique_ptr<Diagram> DiagramBuilder::Build() {
  CheckNotBuilt();
  const std::string where = "DiagramBuilder '" + name_ + "': ";
  std::set<std::string> names;
  for (const auto& s : systems_) {
    if (!names.insert(s->name()).second) {
      throw std::invalid_argument(where + "two systems are named '" + s->name() +
                                  "'; names must be unique within a diagram (use set_name)");
    }
  }
  std::string unconnected;
  for (const auto& s : systems_) {
    for (int i = 0; i < s->num_input_ports(); ++i) {
      const InputPort* in = &s->get_input_port(i);
      if (!connections_.count(in) && !exporting_input_.count(in)) {
        unconnected += (unconnected.empty() ? "" : ", ") + s->name() + "." + in->name();
      }
    }
  }
  if (!unconnected.empty()) {
    throw std::invalid_argument(where + "input(s) neither connected nor exported: " + unconnected);
  }

  built_ = true;
  std::unique_ptr<Diagram> diagram(new Diagram(name_));
  for (auto& s : systems_) s->parent_ = diagram.get();
  diagram->subsystems_ = std::move(systems_);
  diagram->connections_ = std::move(connections_);
  diagram->exporting_input_ = std::move(exporting_input_);
  for (const auto& e : exported_inputs_) diagram->AddInputPort(e.name, e.size);
  for (const auto& [name, port] : exported_outputs_) {
    diagram->AddOutputPort(name, port->size());
    diagram->exported_outputs_.push_back(port);
  }
  diagram->program();  // flattens and checks for algebraic loops now, not at first use
  return diagram;
}

}  // namespace blocksim
