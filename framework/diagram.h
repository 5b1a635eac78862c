#pragma once
// Diagram: a System made of other systems wired together by a DiagramBuilder. Diagrams nest;
// Build() flattens the whole tree into one Program over its leaves.
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "framework/system.h"

namespace blocksim {

class Diagram : public System {
 public:
  /// Subsystems that outlive the diagram (shared elsewhere) forget it as their parent.
  ~Diagram() override;
  bool is_diagram() const final { return true; }

  const std::vector<std::shared_ptr<System>>& subsystems() const { return subsystems_; }
  /// A direct subsystem by name; an unknown name throws listing the names there are.
  const System& GetSubsystemByName(std::string_view name) const;
  /// The output port that drives `input` inside this diagram, or nullptr when `input` is
  /// driven from outside (exported).
  const OutputPort* GetSource(const InputPort& input) const;
  /// Which of this diagram's inputs drives the internal `input` (-1 if none).
  int GetExportingInput(const InputPort& input) const;
  /// The internal output port behind this diagram's output `index`.
  const OutputPort& GetExportedOutput(int index) const { return *exported_outputs_.at(index); }

 private:
  friend class DiagramBuilder;
  explicit Diagram(std::string name) : System(std::move(name)) {}
  std::unique_ptr<Program> Compile() const override;

  std::vector<std::shared_ptr<System>> subsystems_;
  std::unordered_map<const InputPort*, const OutputPort*> connections_;
  std::unordered_map<const InputPort*, int> exporting_input_;
  std::vector<const OutputPort*> exported_outputs_;
};

}  // namespace blocksim
