// Blocks written in Python: subclass blocksim.LeafSystem, declare ports, states and periodic
// updates in __init__, and give outputs, derivatives and updates as Python methods. The C++
// side is PyLeafSystem, which calls them with the GIL held.
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "framework/leaf_system.h"
#include "python/src/bindings.h"

namespace blocksim::python {
namespace {

/// What a hook sees as its `context`: the LeafContext while the hook runs, nothing after it
/// returns (a kept context raises instead of reading a context that may be gone).
struct HookContext {
  const LeafContext* context = nullptr;

  const LeafContext& get() const {
    if (context == nullptr) {
      throw std::runtime_error(
          "a block's hook context is valid only during the call that received it (copy what you "
          "need to keep)");
    }
    return *context;
  }
};

/// What a hook is given to write, and how what it left there is checked.
enum class HookBuffer {
  kMustWrite,          // outputs and derivatives: every entry must be written (it starts as NaN)
  kStartsWithCurrent,  // discrete updates: it holds the current state, kept where not written
};

/// Runs a Python hook on `out`: the hook gets a context that is invalidated when it returns and a
/// numpy array of its own (not a view of the context's memory), made read-only when it returns,
/// so a hook that keeps either gets an exception when it uses them later, never stale memory.
void RunHook(const py::object& function, py::handle self, const LeafContext& c, VectorRef out,
             HookBuffer buffer, const char* what) {
  auto view = std::make_shared<HookContext>(HookContext{&c});
  py::array_t<double> array(static_cast<py::ssize_t>(out.size()));
  double* data = array.mutable_data();
  for (Eigen::Index k = 0; k < out.size(); ++k) {
    data[k] = buffer == HookBuffer::kMustWrite ? std::numeric_limits<double>::quiet_NaN() : out[k];
  }
  struct Invalidate {  // also when the hook raises
    HookContext& view;
    py::array_t<double>& array;
    ~Invalidate() {
      view.context = nullptr;
      // flags.writeable = False, as numpy's own C API clears it (no attribute lookups per call)
      py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    }
  };
  {
    Invalidate invalidate{*view, array};
    if (self) {
      function(self, py::cast(view), array);
    } else {
      function(py::cast(view), array);
    }
  }
  for (Eigen::Index k = 0; k < out.size(); ++k) {
    if (buffer == HookBuffer::kMustWrite && std::isnan(data[k])) {
      throw std::runtime_error(c.system().path() + ": " + what + " left entry " +
                               std::to_string(k) + " of its " + std::to_string(out.size()) +
                               " unwritten (or wrote NaN): write every entry (y[:] = ...)");
    }
    out[k] = data[k];
  }
}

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
  /// Calls the hook with (context, array), the array then copied into `out`.
  void operator()(const LeafContext& c, VectorRef out, HookBuffer buffer, const char* what) const {
    py::gil_scoped_acquire gil;
    RunHook(function_, py::handle(self_), c, out, buffer, what);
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
    return DeclareOutputPort(std::move(name), size,
                             OutputCalc([hook](const LeafContext& c, VectorRef y) {
                               (*hook)(c, y, HookBuffer::kMustWrite, "its output calc");
                             }),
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
    RunHook(override, py::handle(), c, xdot, HookBuffer::kMustWrite, "DoCalcTimeDerivatives");
  }

 private:
  template <int K>
  void Update(const LeafContext& c, VectorRef next) const {
    (*updates_[K])(c, next, HookBuffer::kStartsWithCurrent, "its periodic update");
  }
  void InitializationUpdate(const LeafContext& c, VectorRef next) const {
    (*initialization_)(c, next, HookBuffer::kStartsWithCurrent, "its initialization update");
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

/// The block a Declare* method was called on: one written in Python, its LeafSystem.__init__
/// already run (before it, the C++ block does not exist yet).
PyLeafSystem& Authored(py::handle self, const char* what) {
  if (!py::isinstance(self, py::type::of<LeafSystem>())) {
    throw py::type_error(std::string(what) + " is a method of LeafSystem, called on a " +
                         py::str(py::type::handle_of(self).attr("__name__")).cast<std::string>());
  }
  auto* instance = reinterpret_cast<py::detail::instance*>(self.ptr());
  const auto holder = instance->get_value_and_holder();  // of its first (here: only) C++ type
  if (!holder.holder_constructed()) {
    throw py::type_error(std::string(what) + " on a " +
                         py::str(py::type::handle_of(self).attr("__name__")).cast<std::string>() +
                         " whose LeafSystem.__init__ has not run: call super().__init__(name) "
                         "first in its __init__");
  }
  auto* s = self.cast<LeafSystem*>();
  auto* p = dynamic_cast<PyLeafSystem*>(s);
  if (p == nullptr) {
    throw std::invalid_argument(s->path() + ": " + what +
                                " is for blocks written in Python (subclasses of LeafSystem)");
  }
  return *p;
}

// DirectFeedthrough, ReadsTimeOrState and the context a hook receives.
void BindHookTypes(py::module_& m) {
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

  py::class_<HookContext, std::shared_ptr<HookContext>>(
      m, "LeafContext", "A block's view of the context during one of its hooks (valid only then).")
      .def("time", [](const HookContext& h) { return h.get().time(); })
      .def(
          "input",
          [](const HookContext& h, int port) {
            const LeafContext& c = h.get();
            if (port < 0 || port >= c.num_inputs()) {
              throw py::index_error(c.system().path() + ": context.input(" + std::to_string(port) +
                                    "): the block has " + std::to_string(c.num_inputs()) +
                                    " input port" + (c.num_inputs() == 1 ? "" : "s"));
            }
            return Copy(c.input(port));
          },
          "port"_a)
      .def("continuous_state",
           [](const HookContext& h) { return Copy(h.get().continuous_state()); })
      .def("discrete_state", [](const HookContext& h) { return Copy(h.get().discrete_state()); })
      .def("random_stream", [](const HookContext& h) { return h.get().random_stream(); });
}

}  // namespace

void BindLeafSystem(py::module_& m) {
  BindHookTypes(m);
  py::class_<LeafSystem, PyLeafSystem, System>(m, "LeafSystem")
      .def(py::init_alias<std::string>(), "name"_a)
      .def("num_continuous_states", &LeafSystem::num_continuous_states)
      .def("num_discrete_states", &LeafSystem::num_discrete_states)
      .def("default_continuous_state", &LeafSystem::default_continuous_state)
      .def("default_discrete_state", &LeafSystem::default_discrete_state)
      .def(
          "DeclareInputPort",
          [](py::object self, std::string name, int size) -> const InputPort& {
            return Authored(self, "DeclareInputPort").PyDeclareInputPort(std::move(name), size);
          },
          "name"_a, "size"_a, py::return_value_policy::reference_internal)
      .def(
          "DeclareOutputPort",
          [](py::object self, std::string name, int size, py::object calc,
             DirectFeedthrough feedthrough, ReadsTimeOrState reads) -> const OutputPort& {
            return Authored(self, "DeclareOutputPort")
                .PyDeclareOutputPort(self, std::move(name), size, std::move(calc),
                                     std::move(feedthrough), reads);
          },
          "name"_a, "size"_a, "calc"_a, "feedthrough"_a, "reads"_a = ReadsTimeOrState::kYes,
          py::return_value_policy::reference_internal,
          "calc(context, y) writes the output into the array y (y[:] = ...)")
      .def(
          "DeclareContinuousState",
          [](py::object self, const Vector& initial) {
            Authored(self, "DeclareContinuousState").PyDeclareContinuousState(initial);
          },
          "initial"_a, "ẋ comes from the block's DoCalcTimeDerivatives(context, xdot)")
      .def(
          "DeclareDiscreteState",
          [](py::object self, const Vector& initial) {
            Authored(self, "DeclareDiscreteState").PyDeclareDiscreteState(initial);
          },
          "initial"_a)
      .def(
          "DeclarePeriodicDiscreteUpdate",
          [](py::object self, double period_s, double offset_s, py::object update) {
            Authored(self, "DeclarePeriodicDiscreteUpdate")
                .PyDeclarePeriodicDiscreteUpdate(self, period_s, offset_s, std::move(update));
          },
          "period_s"_a, "offset_s"_a, "update"_a,
          "update(context, next) writes the next discrete state into next (it holds the current "
          "one)")
      .def(
          "DeclareInitializationUpdate",
          [](py::object self, py::object update) {
            Authored(self, "DeclareInitializationUpdate")
                .PyDeclareInitializationUpdate(self, std::move(update));
          },
          "update"_a);
}

}  // namespace blocksim::python
