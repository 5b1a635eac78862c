#pragma once
// DiagramBuilder: AddSystem, Connect, ExportInput/ExportOutput, then Build() checks the whole
// wiring once — every input driven, sizes equal, names unique, no algebraic loop — and throws
// with the culprits named.
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "framework/diagram.h"

namespace blocksim {

class DiagramBuilder {
 public:
  explicit DiagramBuilder(std::string name = "diagram") : name_(std::move(name)) {}

  template <class S, class... Args>
  S& AddSystem(Args&&... args) {
    return AddSystem(std::make_unique<S>(std::forward<Args>(args)...));
  }
  template <class S>
  S& AddSystem(std::unique_ptr<S> system) {
    return AddSystem(std::shared_ptr<S>(std::move(system)));
  }
  /// Shared ownership, for owners besides the diagram (the Python bindings keep a Python block's
  /// object alive through its pointer's deleter). A system joins one builder in its life.
  template <class S>
  S& AddSystem(std::shared_ptr<S> system) {
    S& ref = *system;
    Add(std::move(system));
    return ref;
  }

  /// Wires `output` to `input`. Both must belong to systems added here; sizes must match; an
  /// input takes one source only.
  void Connect(const OutputPort& output, const InputPort& input);
  /// Makes `input` an input of the diagram, named `name` (default: the port's name). Exporting
  /// several internal inputs under one name drives them all from that one diagram input.
  int ExportInput(const InputPort& input, std::string name = "");
  /// Makes `output` an output of the diagram, named `name` (default: the port's name).
  int ExportOutput(const OutputPort& output, std::string name = "");

  /// Checks the wiring and returns the diagram. The builder is empty afterwards.
  std::unique_ptr<Diagram> Build();

 private:
  void Add(std::shared_ptr<System> system);
  void CheckOwned(const System& system, const std::string& what) const;
  void CheckNotBuilt() const;

  std::string name_;
  bool built_ = false;
  std::vector<std::shared_ptr<System>> systems_;
  std::unordered_map<const InputPort*, const OutputPort*> connections_;
  struct ExportedInput {
    std::string name;
    int size;
    std::vector<const InputPort*> targets;
  };
  std::vector<ExportedInput> exported_inputs_;
  std::unordered_map<const InputPort*, int> exporting_input_;
  std::vector<std::pair<std::string, const OutputPort*>> exported_outputs_;
};

}  // namespace blocksim
