#pragma once
// System: the common base of leaf blocks and diagrams. A system declares its ports and states
// once, in its constructor; every run-time value lives in a Context (framework/context.h), so
// one system can be simulated many times, or in many threads at once.
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "framework/port.h"
#include "framework/types.h"

namespace blocksim {

class Context;
class Diagram;
struct Program;

class System {
 public:
  virtual ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const std::string& name() const { return name_; }
  /// Renames the system; only allowed before it is added to a DiagramBuilder's Build().
  void set_name(std::string name);
  /// Names from the root diagram down, joined by '/': "experiment/controller/step2".
  std::string path() const;
  const Diagram* parent() const { return parent_; }
  virtual bool is_diagram() const = 0;

  int num_input_ports() const { return static_cast<int>(inputs_.size()); }
  int num_output_ports() const { return static_cast<int>(outputs_.size()); }
  const InputPort& get_input_port(int index) const;
  const OutputPort& get_output_port(int index) const;
  /// Lookup by name; an unknown name throws, listing the ports this system has.
  const InputPort& get_input_port(std::string_view name) const;
  const OutputPort& get_output_port(std::string_view name) const;

  /// A context holding this system's default states, time 0 and zero inputs (unfixed).
  std::unique_ptr<Context> CreateDefaultContext() const;
  /// Computes every output from the context and returns the one asked for: an output of this
  /// system, or of any system inside it.
  ConstVectorRef EvalOutput(Context& context, const OutputPort& port) const;
  ConstVectorRef EvalOutput(Context& context, std::string_view port_name) const;
  /// ẋ of the whole continuous state at the context's time and state.
  void CalcTimeDerivatives(Context& context, Vector* derivatives) const;
  /// The next discrete state of the whole system if every periodic update fired now, from the
  /// context's values (the updates' semantics: all read the pre-event context).
  void CalcDiscreteUpdate(Context& context, Vector* next) const;
  /// DOT text: leaves as nodes with their ports, subdiagrams as clusters.
  std::string GetGraphvizString() const;

  /// The flattened evaluation program (leaves, offsets, order). Built once.
  const Program& program() const;

 protected:
  explicit System(std::string name);
  const InputPort& AddInputPort(std::string name, int size);
  const OutputPort& AddOutputPort(std::string name, int size);
  /// Flattens this system into a program. Leaves do this lazily; diagrams at Build().
  virtual std::unique_ptr<Program> Compile() const = 0;
  /// Throws std::invalid_argument "<path>: <what>" (parameter checks in constructors).
  [[noreturn]] void ThrowInvalid(const std::string& what) const;
  /// Throws std::logic_error naming `what` once the system joined a builder or was compiled
  /// (a context made): its ports and states are fixed from then on.
  void CheckStillDeclarable(const std::string& what) const;

 private:
  friend class DiagramBuilder;
  friend class Diagram;
  void CheckPortName(const std::string& name, int size) const;

  std::string name_;
  const Diagram* parent_ = nullptr;
  bool added_to_builder_ = false;  // a system belongs to one diagram in its life
  std::vector<std::unique_ptr<InputPort>> inputs_;
  std::vector<std::unique_ptr<OutputPort>> outputs_;
  mutable std::once_flag compile_once_;
  mutable std::unique_ptr<Program> program_;
};

}  // namespace blocksim
