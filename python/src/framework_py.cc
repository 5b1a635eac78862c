// The framework: ports, systems, diagrams and their builder, contexts, the simulator, logs,
// SimulationError and the Monte Carlo API.
#include "framework/analysis/monte_carlo.h"
#include "framework/diagram.h"
#include "framework/diagram_builder.h"
#include "framework/format.h"
#include "framework/log.h"
#include "framework/simulator.h"
#include "python/src/bindings.h"
#include "python/src/fields_py.h"

namespace blocksim::python {
namespace {

// SimulationError as a Python exception class carrying the time `t`, like the C++ one.
void BindSimulationError(py::module_& m) {
  static py::exception<SimulationError> error(m, "SimulationError", PyExc_RuntimeError);
  error.doc() =
      "A run stopped: a value became NaN/Inf or a monitor said stop. Attribute t: the time.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SimulationError& e) {
      py::object instance = py::handle(error.ptr())(e.what());
      instance.attr("t") = e.t;
      PyErr_SetObject(error.ptr(), instance.ptr());
    }
  });
}

// A Python callable of (index, seed) returning a SampleOutput, a (values, note) pair or a
// sequence of numbers, as the C++ SampleFunction. Called from the study's threads.
SampleFunction SampleFunctionOf(py::function f) {
  auto held = std::shared_ptr<py::function>(new py::function(std::move(f)), [](py::function* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
  return [held](std::int64_t index, std::uint64_t seed) {
    py::gil_scoped_acquire gil;
    py::object r = (*held)(index, seed);
    if (py::isinstance<SampleOutput>(r)) return r.cast<SampleOutput>();
    if (py::isinstance<py::tuple>(r) && py::len(r) == 2 &&
        py::isinstance<py::str>(r[py::int_(1)])) {
      return SampleOutput{r[py::int_(0)].cast<std::vector<double>>(),
                          r[py::int_(1)].cast<std::string>()};
    }
    return SampleOutput{r.cast<std::vector<double>>(), ""};
  };
}

// The whole concatenated state, refused at another size (Eigen would resize it).
void SetWhole(Vector& state, const Vector& x, const char* what) {
  if (x.size() != state.size()) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(x.size()) +
                                " values for a state of size " + std::to_string(state.size()));
  }
  state = x;
}

void BindPorts(py::module_& m) {
  py::class_<InputPort>(m, "InputPort")
      .def("name", &InputPort::name)
      .def("size", &InputPort::size)
      .def("index", &InputPort::index)
      .def("get_system", &InputPort::system, py::return_value_policy::reference)
      .def("FullName", &InputPort::FullName)
      .def("__repr__", [](const InputPort& p) {
        return "<InputPort " + p.FullName() + " [" + std::to_string(p.size()) + "]>";
      });
  py::class_<OutputPort>(m, "OutputPort")
      .def("name", &OutputPort::name)
      .def("size", &OutputPort::size)
      .def("index", &OutputPort::index)
      .def("get_system", &OutputPort::system, py::return_value_policy::reference)
      .def("FullName", &OutputPort::FullName)
      .def("__repr__", [](const OutputPort& p) {
        return "<OutputPort " + p.FullName() + " [" + std::to_string(p.size()) + "]>";
      });
}

void BindSystems(py::module_& m) {
  py::class_<System>(m, "System")
      .def("name", &System::name)
      .def("set_name", &System::set_name, "name"_a)
      .def("path", &System::path)
      .def("is_diagram", &System::is_diagram)
      .def("num_input_ports", &System::num_input_ports)
      .def("num_output_ports", &System::num_output_ports)
      .def("get_input_port", py::overload_cast<int>(&System::get_input_port, py::const_), "index"_a,
           py::return_value_policy::reference_internal)
      .def("get_input_port",
           py::overload_cast<std::string_view>(&System::get_input_port, py::const_), "name"_a,
           py::return_value_policy::reference_internal)
      .def("get_output_port", py::overload_cast<int>(&System::get_output_port, py::const_),
           "index"_a, py::return_value_policy::reference_internal)
      .def("get_output_port",
           py::overload_cast<std::string_view>(&System::get_output_port, py::const_), "name"_a,
           py::return_value_policy::reference_internal)
      .def("CreateDefaultContext", &System::CreateDefaultContext, py::keep_alive<0, 1>())
      .def(
          "EvalOutput",
          [](const System& s, Context& c, const OutputPort& port) {
            return Copy(s.EvalOutput(c, port));
          },
          "context"_a, "port"_a)
      .def(
          "EvalOutput",
          [](const System& s, Context& c, const std::string& name) {
            return Copy(s.EvalOutput(c, name));
          },
          "context"_a, "port_name"_a)
      .def(
          "CalcTimeDerivatives",
          [](const System& s, Context& c) {
            Vector xdot;
            s.CalcTimeDerivatives(c, &xdot);
            return xdot;
          },
          "context"_a)
      .def("GetGraphvizString", &System::GetGraphvizString)
      .def("__repr__", [](py::handle self) {
        return "<" + py::str(py::type::handle_of(self).attr("__name__")).cast<std::string>() +
               " '" + self.cast<const System&>().path() + "'>";
      });

  py::class_<Diagram, System>(m, "Diagram")
      .def("subsystems",
           [](py::object self) {
             py::list out;
             for (const auto& s : self.cast<const Diagram&>().subsystems()) {
               out.append(py::cast(s.get(), py::return_value_policy::reference_internal, self));
             }
             return out;
           })
      .def("GetSubsystemByName", &Diagram::GetSubsystemByName, "name"_a,
           py::return_value_policy::reference_internal);

  py::class_<DiagramBuilder>(m, "DiagramBuilder")
      .def(py::init<std::string>(), "name"_a = "diagram")
      .def(
          "AddSystem",
          [](DiagramBuilder& b, py::object system) {
            b.AddSystem(SharedKeepingPythonAlive<System>(system, "DiagramBuilder.AddSystem"));
            return system;
          },
          "system"_a, "Adds the block (or diagram) and returns it; the diagram keeps it alive.")
      .def("Connect", &DiagramBuilder::Connect, "output"_a, "input"_a)
      .def("ExportInput", &DiagramBuilder::ExportInput, "input"_a, "name"_a = "")
      .def("ExportOutput", &DiagramBuilder::ExportOutput, "output"_a, "name"_a = "")
      .def("Build", &DiagramBuilder::Build);
}

void BindContext(py::module_& m) {
  py::class_<Context>(m, "Context")
      .def("get_system", &Context::system, py::return_value_policy::reference)
      .def("time", &Context::time)
      .def("set_time", &Context::set_time, "t"_a)
      .def("continuous_state", [](const Context& c) { return Vector(c.continuous_state()); })
      .def(
          "continuous_state",
          [](const Context& c, const System& leaf) { return Copy(c.continuous_state(leaf)); },
          "leaf"_a)
      .def("discrete_state", [](const Context& c) { return Vector(c.discrete_state()); })
      .def(
          "discrete_state",
          [](const Context& c, const System& leaf) { return Copy(c.discrete_state(leaf)); },
          "leaf"_a)
      .def(
          "SetContinuousState",
          [](Context& c, const Vector& x) {
            SetWhole(c.upd_continuous_state(), x, "SetContinuousState");
          },
          "x"_a)
      .def("SetContinuousState", &Context::SetContinuousState, "leaf"_a, "x"_a)
      .def(
          "SetDiscreteState",
          [](Context& c, const Vector& x) {
            SetWhole(c.upd_discrete_state(), x, "SetDiscreteState");
          },
          "x"_a)
      .def("SetDiscreteState", &Context::SetDiscreteState, "leaf"_a, "x"_a)
      .def("FixInputPort", py::overload_cast<int, const Vector&>(&Context::FixInputPort), "index"_a,
           "value"_a)
      .def("FixInputPort",
           py::overload_cast<const InputPort&, const Vector&>(&Context::FixInputPort), "port"_a,
           "value"_a)
      .def("CheckInputsFixed", &Context::CheckInputsFixed)
      .def("SetRandomSeed", &Context::SetRandomSeed, "seed"_a)
      .def("random_seed", &Context::random_seed)
      .def("__repr__", [](const Context& c) {
        return "<Context of '" + c.system().path() + "' at t = " + FormatNumber(c.time()) + ">";
      });
}

void BindSimulator(py::module_& m) {
  BindEnum(m, "IntegrationScheme", IntegrationSchemeNames());
  m.def("ParseIntegrationScheme", &ParseIntegrationScheme, "name"_a);

  BindFields(py::class_<Rk45Settings>(m, "Rk45Settings"));
  BindFields(py::class_<SimulatorConfig>(m, "SimulatorConfig"));

  py::class_<IntegratorStats>(m, "IntegratorStats")
      .def_readonly("steps", &IntegratorStats::steps)
      .def_readonly("rejected_steps", &IntegratorStats::rejected_steps)
      .def_readonly("derivative_evaluations", &IntegratorStats::derivative_evaluations)
      .def("__repr__", [](const IntegratorStats& s) {
        return "<IntegratorStats steps=" + std::to_string(s.steps) +
               " rejected_steps=" + std::to_string(s.rejected_steps) +
               " derivative_evaluations=" + std::to_string(s.derivative_evaluations) + ">";
      });

  py::class_<Simulator>(m, "Simulator")
      .def(py::init<const System&, SimulatorConfig>(), "system"_a, "config"_a = SimulatorConfig{},
           py::keep_alive<1, 2>())
      .def("get_context", &Simulator::get_context, py::return_value_policy::reference_internal)
      .def("get_mutable_context", &Simulator::get_mutable_context,
           py::return_value_policy::reference_internal)
      .def("Initialize", &Simulator::Initialize, py::call_guard<py::gil_scoped_release>())
      .def("AdvanceTo", &Simulator::AdvanceTo, "t_final"_a,
           py::call_guard<py::gil_scoped_release>(),
           "Advances to t_final with the GIL released (blocks written in Python take it back).")
      .def(
          "set_monitor",
          [](Simulator& s, py::object monitor) {
            if (monitor.is_none()) return s.set_monitor(nullptr);
            auto held =
                std::shared_ptr<py::object>(new py::object(std::move(monitor)), [](py::object* p) {
                  py::gil_scoped_acquire gil;
                  delete p;
                });
            s.set_monitor([held](const Context& c) {
              py::gil_scoped_acquire gil;
              (*held)(py::cast(&c, py::return_value_policy::reference));
            });
          },
          "monitor"_a,
          "monitor(context) after every event time; raise to stop the run. None removes it.")
      .def("integrator_stats", &Simulator::integrator_stats, py::return_value_policy::copy)
      .def("num_discrete_updates", &Simulator::num_discrete_updates)
      .def("num_event_times", &Simulator::num_event_times);
}

void BindLogs(py::module_& m) {
  py::class_<Log>(m, "Log")
      .def_readonly("column_names", &Log::column_names)
      .def_property_readonly("times",
                             [](const Log& l) {
                               return py::array_t<double>(static_cast<py::ssize_t>(l.times.size()),
                                                          l.times.data());
                             })
      .def_property_readonly(
          "values",
          [](const Log& l) {
            return py::array_t<double>(
                {static_cast<py::ssize_t>(l.num_samples()), static_cast<py::ssize_t>(l.width())},
                l.values.data());
          },
          "num_samples × width array, one row per sample")
      .def("width", &Log::width)
      .def("num_samples", &Log::num_samples)
      .def("__len__", &Log::num_samples)
      .def("ColumnIndex", &Log::ColumnIndex, "name"_a)
      .def(
          "column",
          [](const Log& l, const std::string& name) {
            const int c = l.ColumnIndex(name);
            py::array_t<double> out(static_cast<py::ssize_t>(l.num_samples()));
            auto o = out.mutable_unchecked<1>();
            for (std::size_t k = 0; k < l.num_samples(); ++k) o(k) = l.value(k, c);
            return out;
          },
          "name"_a, "the column named `name` as an array (an unknown name lists the columns)")
      .def("__repr__", [](const Log& l) {
        return "<Log " + std::to_string(l.num_samples()) + " samples × " +
               std::to_string(l.width()) + " columns>";
      });
  m.def("WriteCsv", &WriteCsv, "path"_a, "logs"_a, py::call_guard<py::gil_scoped_release>());
}

void BindMonteCarlo(py::module_& m) {
  // Monte Carlo (framework/analysis).
  m.def("SampleSeed", &SampleSeed, "base_seed"_a, "index"_a);
  py::class_<SampleOutput>(m, "SampleOutput")
      .def(py::init([](std::vector<double> values, std::string note) {
             return SampleOutput{std::move(values), std::move(note)};
           }),
           "values"_a = std::vector<double>{}, "note"_a = "")
      .def_readwrite("values", &SampleOutput::values)
      .def_readwrite("note", &SampleOutput::note);
  py::class_<MonteCarloResult>(m, "MonteCarloResult")
      .def_readonly("index", &MonteCarloResult::index)
      .def_readonly("seed", &MonteCarloResult::seed)
      .def_readonly("output", &MonteCarloResult::output)
      .def_readonly("wall_s", &MonteCarloResult::wall_s)
      .def_readonly("error", &MonteCarloResult::error)
      .def("__repr__", [](const MonteCarloResult& r) {
        return "<MonteCarloResult index=" + std::to_string(r.index) +
               (r.error.empty() ? "" : " error='" + r.error + "'") + ">";
      });
  py::class_<MonteCarloOptions>(m, "MonteCarloOptions")
      .def(
          py::init([](std::uint64_t base_seed, int num_threads,
                      std::function<bool(std::int64_t)> skip,
                      std::function<void(const MonteCarloResult&)> on_result) {
            return MonteCarloOptions{base_seed, num_threads, std::move(skip), std::move(on_result)};
          }),
          "base_seed"_a = 0, "num_threads"_a = 0, "skip"_a = nullptr, "on_result"_a = nullptr)
      .def_readwrite("base_seed", &MonteCarloOptions::base_seed)
      .def_readwrite("num_threads", &MonteCarloOptions::num_threads)
      .def_readwrite("skip", &MonteCarloOptions::skip)
      .def_readwrite("on_result", &MonteCarloOptions::on_result);
  m.def(
      "RunMonteCarlo",
      [](std::int64_t num_samples, py::function run, const MonteCarloOptions& options) {
        SampleFunction f = SampleFunctionOf(std::move(run));
        py::gil_scoped_release release;
        return RunMonteCarlo(num_samples, f, options);
      },
      "num_samples"_a, "run"_a, "options"_a = MonteCarloOptions{},
      "run(index, seed) on threads, the GIL released: C++ work inside run (RunExperiment) runs in "
      "parallel");
  m.def(
      "RunSample",
      [](py::function run, std::int64_t index, std::uint64_t seed) {
        SampleFunction f = SampleFunctionOf(std::move(run));
        py::gil_scoped_release release;
        return RunSample(f, index, seed);
      },
      "run"_a, "index"_a, "seed"_a);
}

}  // namespace

void BindFramework(py::module_& m) {
  BindSimulationError(m);
  BindPorts(m);
  BindSystems(m);
  BindContext(m);
  BindSimulator(m);
  BindLogs(m);
  BindMonteCarlo(m);
}

}  // namespace blocksim::python
