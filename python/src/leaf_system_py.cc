// Blocks written in Python: subclass blocksim.LeafSystem, declare ports, states and periodic
// updates in __init__, and give outputs, derivatives and updates as Python methods. The C++
// side is PyLeafSystem, which calls them with the GIL held.
#include <utility>
#include <vector>

#include "framework/leaf_system.h"
#include "python/src/bindings.h"

namespace blocksim::python {
namespace {

/// A Python callable a block's hook runs. A method of the block itself is kept as its function
/// and called with the block's Python object, so that the block does not own a reference to
/// itself (a cycle Python's collector cannot see).
class PyHook {
 public:
  PyHook(py::object callable, py::handle self) {
    if (py::hasattr(callable, "__self__") && callable.attr("__self__").ptr() == self.ptr()) {
      function_ = callable.attr("__func__");
      self_ = self.ptr();  // borrowed: the Python object owns the block, so it outlives it
    } else {
      function_ = std::move(callable);
    }
  }
  PyHook(const PyHook&) = delete;
  ~PyHook() {
    py::gil_scoped_acquire gil;
    function_ = py::object();
  }
  /// Calls the hook with (context, writable view of `out`).
  void operator()(const LeafContext& c, VectorRef out) const {
    py::gil_scoped_acquire gil;
    py::object context = py::cast(&c, py::return_value_policy::reference);
    if (self_ != nullptr) {
      function_(py::handle(self_), context, WritableView(out));
    } else {
      function_(context, WritableView(out));
    }
  }

 private:
  py::object function_;
  PyObject* self_ = nullptr;
};

class PyLeafSystem : public LeafSystem {
 public:
  // C++ refers to a periodic update by member pointer; a Python block has up to this many.
  static constexpr int kMaxPeriodicUpdates = 8;

  explicit PyLeafSystem(std::string name) : LeafSystem(std::move(name)) {}

  const InputPort& PyDeclareInputPort(std::string name, int size) {
    return DeclareInputPort(std::move(name), size);
  }
  const OutputPort& PyDeclareOutputPort(py::handle self, std::string name, int size,
                                        py::object calc, DirectFeedthrough feedthrough,
                                        ReadsTimeOrState reads) {
    auto hook = std::make_shared<const PyHook>(std::move(calc), self);
    return DeclareOutputPort(
        std::move(name), size,
        OutputCalc([hook](const LeafContext& c, VectorRef y) { (*hook)(c, y); }),
        std::move(feedthrough), reads);
  }
  void PyDeclareContinuousState(const Vector& initial) { DeclareContinuousState(initial); }
  void PyDeclareDiscreteState(const Vector& initial) { DeclareDiscreteState(initial); }
  void PyDeclarePeriodicDiscreteUpdate(py::handle self, double period_s, double offset_s,
                                       py::object update) {
    const int k = static_cast<int>(updates_.size());
    if (k == kMaxPeriodicUpdates) {
      ThrowInvalid("a block written in Python has at most " + std::to_string(kMaxPeriodicUpdates) +
                   " periodic updates");
    }
    updates_.push_back(std::make_unique<PyHook>(std::move(update), self));
    try {
      DeclareUpdate(k, period_s, offset_s, std::make_integer_sequence<int, kMaxPeriodicUpdates>{});
    } catch (...) {  // a refused period: the slot stays free
      updates_.pop_back();
      throw;
    }
  }
  void PyDeclareInitializationUpdate(py::handle self, py::object update) {
    initialization_ = std::make_unique<PyHook>(std::move(update), self);
    DeclareInitializationUpdate(&PyLeafSystem::InitializationUpdate);
  }

  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override {
    py::gil_scoped_acquire gil;
    py::function override =
        py::get_override(static_cast<const LeafSystem*>(this), "DoCalcTimeDerivatives");
    if (!override) return LeafSystem::DoCalcTimeDerivatives(c, xdot);
    override(py::cast(&c, py::return_value_policy::reference), WritableView(xdot));
  }

 private:
  template <int K>
  void Update(const LeafContext& c, VectorRef next) const {
    (*updates_[K])(c, next);
  }
  void InitializationUpdate(const LeafContext& c, VectorRef next) const {
    (*initialization_)(c, next);
  }
  template <int... K>
  void DeclareUpdate(int k, double period_s, double offset_s, std::integer_sequence<int, K...>) {
    ((K == k ? DeclarePeriodicDiscreteUpdate(period_s, offset_s, &PyLeafSystem::Update<K>)
             : void()),
     ...);
  }

  std::vector<std::unique_ptr<PyHook>> updates_;
  std::unique_ptr<PyHook> initialization_;
};

PyLeafSystem& Authored(LeafSystem& s, const char* what) {
  auto* p = dynamic_cast<PyLeafSystem*>(&s);
  if (p == nullptr) {
    throw std::invalid_argument(s.path() + ": " + what +
                                " is for blocks written in Python (subclasses of LeafSystem)");
  }
  return *p;
}

}  // namespace

void BindLeafSystem(py::module_& m) {
  py::class_<DirectFeedthrough>(m, "DirectFeedthrough")
      .def_static("None_", &DirectFeedthrough::None,
                  "no input is read directly (None is a Python keyword)")
      .def_static("All", &DirectFeedthrough::All)
      .def_static("On", &DirectFeedthrough::On, "input_names"_a)
      .def("all", &DirectFeedthrough::all)
      .def("inputs", &DirectFeedthrough::inputs);

  py::enum_<ReadsTimeOrState>(m, "ReadsTimeOrState")
      .value("kYes", ReadsTimeOrState::kYes)
      .value("kNo", ReadsTimeOrState::kNo);

  py::class_<LeafContext>(
      m, "LeafContext", "A block's view of the context during one of its hooks (valid only then).")
      .def("time", &LeafContext::time)
      .def(
          "input", [](const LeafContext& c, int port) { return Copy(c.input(port)); }, "port"_a)
      .def("continuous_state", [](const LeafContext& c) { return Copy(c.continuous_state()); })
      .def("discrete_state", [](const LeafContext& c) { return Copy(c.discrete_state()); })
      .def("random_stream", &LeafContext::random_stream);

  py::class_<LeafSystem, PyLeafSystem, System>(m, "LeafSystem")
      .def(py::init_alias<std::string>(), "name"_a)
      .def("num_continuous_states", &LeafSystem::num_continuous_states)
      .def("num_discrete_states", &LeafSystem::num_discrete_states)
      .def("default_continuous_state", &LeafSystem::default_continuous_state)
      .def("default_discrete_state", &LeafSystem::default_discrete_state)
      .def(
          "DeclareInputPort",
          [](LeafSystem& s, std::string name, int size) -> const InputPort& {
            return Authored(s, "DeclareInputPort").PyDeclareInputPort(std::move(name), size);
          },
          "name"_a, "size"_a, py::return_value_policy::reference_internal)
      .def(
          "DeclareOutputPort",
          [](py::object self, std::string name, int size, py::object calc,
             DirectFeedthrough feedthrough, ReadsTimeOrState reads) -> const OutputPort& {
            return Authored(self.cast<LeafSystem&>(), "DeclareOutputPort")
                .PyDeclareOutputPort(self, std::move(name), size, std::move(calc),
                                     std::move(feedthrough), reads);
          },
          "name"_a, "size"_a, "calc"_a, "feedthrough"_a, "reads"_a = ReadsTimeOrState::kYes,
          py::return_value_policy::reference_internal,
          "calc(context, y) writes the output into the array y (y[:] = ...)")
      .def(
          "DeclareContinuousState",
          [](LeafSystem& s, const Vector& initial) {
            Authored(s, "DeclareContinuousState").PyDeclareContinuousState(initial);
          },
          "initial"_a, "ẋ comes from the block's DoCalcTimeDerivatives(context, xdot)")
      .def(
          "DeclareDiscreteState",
          [](LeafSystem& s, const Vector& initial) {
            Authored(s, "DeclareDiscreteState").PyDeclareDiscreteState(initial);
          },
          "initial"_a)
      .def(
          "DeclarePeriodicDiscreteUpdate",
          [](py::object self, double period_s, double offset_s, py::object update) {
            Authored(self.cast<LeafSystem&>(), "DeclarePeriodicDiscreteUpdate")
                .PyDeclarePeriodicDiscreteUpdate(self, period_s, offset_s, std::move(update));
          },
          "period_s"_a, "offset_s"_a, "update"_a,
          "update(context, next) writes the next discrete state into next (it holds the current "
          "one)")
      .def(
          "DeclareInitializationUpdate",
          [](py::object self, py::object update) {
            Authored(self.cast<LeafSystem&>(), "DeclareInitializationUpdate")
                .PyDeclareInitializationUpdate(self, std::move(update));
          },
          "update"_a);
}

}  // namespace blocksim::python
