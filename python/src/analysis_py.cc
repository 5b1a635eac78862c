// Loop analysis (framework/analysis/linearize.h, loop_margins.h, diagrams/loop_analysis.h):
// matrices and frequency responses come back as numpy arrays, complex where they are.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "diagrams/loop_analysis.h"
#include "framework/analysis/failure_bound.h"
#include "framework/analysis/linearize.h"
#include "framework/analysis/loop_margins.h"
#include "python/src/bindings.h"

namespace blocksim::python {

namespace {

// responses[k] (rows × cols) as one array of shape (len(ω), rows, cols).
py::array_t<std::complex<double>> Stack(const std::vector<Eigen::MatrixXcd>& responses) {
  const py::ssize_t n = static_cast<py::ssize_t>(responses.size());
  const py::ssize_t rows = n ? responses[0].rows() : 0, cols = n ? responses[0].cols() : 0;
  py::array_t<std::complex<double>> out({n, rows, cols});
  auto view = out.mutable_unchecked<3>();
  for (py::ssize_t k = 0; k < n; ++k)
    for (py::ssize_t r = 0; r < rows; ++r)
      for (py::ssize_t c = 0; c < cols; ++c) view(k, r, c) = responses[k](r, c);
  return out;
}

void BindLinearize(py::module_& m) {
  py::class_<LinearizeOptions>(m, "LinearizeOptions")
      .def(py::init<>())
      .def_readwrite("relative_step", &LinearizeOptions::relative_step)
      .def_readwrite("tolerance", &LinearizeOptions::tolerance);
  py::class_<LinearModel>(m, "LinearModel")
      .def_readonly("A", &LinearModel::A)
      .def_readonly("B", &LinearModel::B)
      .def_readonly("C", &LinearModel::C)
      .def_readonly("D", &LinearModel::D)
      .def_readonly("period_s", &LinearModel::period_s)
      .def_readonly("x0", &LinearModel::x0)
      .def_readonly("u0", &LinearModel::u0)
      .def_readonly("y0", &LinearModel::y0)
      .def_readonly("f0", &LinearModel::f0)
      .def_readonly("state_names", &LinearModel::state_names)
      .def_readonly("input_names", &LinearModel::input_names)
      .def_readonly("output_names", &LinearModel::output_names)
      .def_readonly("time_s", &LinearModel::time_s)
      .def_readonly("error_estimate", &LinearModel::error_estimate)
      .def_readonly("worst_entry", &LinearModel::worst_entry)
      .def_readonly("trusted", &LinearModel::trusted)
      .def("discrete", &LinearModel::discrete)
      .def(
          "EquilibriumMiss",
          [](const LinearModel& model) {
            std::string state;
            const double miss = model.EquilibriumMiss(&state);
            return py::make_tuple(miss, state);
          },
          "(miss, state): the largest |dx/dt| (or |x(k+1) - x(k)|) and the state's name")
      .def("CheckEquilibrium", &LinearModel::CheckEquilibrium, "tolerance"_a);
  m.def("FailureBound", &FailureBound, "runs"_a, "failures"_a = 0, "confidence"_a = 0.99,
        "The one-sided Clopper-Pearson upper bound on a failure probability after `failures` of "
        "`runs` runs failed, at `confidence`.");
  m.def("Linearize", &Linearize, "system"_a, "context"_a, "inputs"_a = std::vector<std::string>{},
        "outputs"_a = std::vector<std::string>{}, "options"_a = LinearizeOptions{});
  py::class_<PeriodicMapOptions>(m, "PeriodicMapOptions")
      .def(py::init<>())
      .def_readwrite("differences", &PeriodicMapOptions::differences)
      .def_readwrite("simulator", &PeriodicMapOptions::simulator)
      .def_readwrite("inputs", &PeriodicMapOptions::inputs);
  m.def("LinearizePeriodicMap", &LinearizePeriodicMap, "system"_a, "context"_a, "period_s"_a,
        "options"_a = PeriodicMapOptions{}, py::call_guard<py::gil_scoped_release>());
  m.def("StateNames", &StateNames, "system"_a);
  m.def("AdvancePeriodicMap", &AdvancePeriodicMap, "system"_a, "context"_a, "period_s"_a, "z0"_a,
        "periods"_a, "simulator"_a = SimulatorConfig{}, py::call_guard<py::gil_scoped_release>());

  py::class_<Mode>(m, "Mode")
      .def_readonly("eigenvalue", &Mode::eigenvalue)
      .def_readonly("s", &Mode::s)
      .def_readonly("magnitude", &Mode::magnitude)
      .def_readonly("frequency_hz", &Mode::frequency_hz)
      .def_readonly("conjugate_pair", &Mode::conjugate_pair)
      .def_readonly("neutral", &Mode::neutral)
      .def_readonly("states", &Mode::states);
  m.def("Modes", &Modes, "model"_a, "min_share"_a = 0.05);
  py::class_<Stability>(m, "Stability")
      .def_readonly("spectral_radius", &Stability::spectral_radius)
      .def_readonly("loop_radius", &Stability::loop_radius)
      .def_readonly("num_neutral", &Stability::num_neutral)
      .def_readonly("stable", &Stability::stable);
  m.def("AssessStability", py::overload_cast<const LinearModel&>(&AssessStability), "model"_a);
  m.attr("kNeutralTolerance") = kNeutralTolerance;
}

void BindLoops(py::module_& m) {
  py::class_<LoopTransfer>(m, "LoopTransfer")
      .def_readonly("A", &LoopTransfer::A)
      .def_readonly("B", &LoopTransfer::B)
      .def_readonly("C", &LoopTransfer::C)
      .def_readonly("D", &LoopTransfer::D)
      .def_readonly("period_s", &LoopTransfer::period_s)
      .def_readonly("channel_names", &LoopTransfer::channel_names)
      .def_readonly("state_names", &LoopTransfer::state_names)
      .def("num_channels", &LoopTransfer::num_channels)
      .def(
          "At", [](const LoopTransfer& l, const Vector& omega) { return Stack(l.At(omega)); },
          "omega_rad_s"_a, "L(e^{jwT}) at every w: an array (len(w), channels, channels)")
      .def("Channel", &LoopTransfer::Channel, "j"_a)
      .def("ClosedLoopMap", &LoopTransfer::ClosedLoopMap)
      .def("WithDelay", &LoopTransfer::WithDelay, "samples"_a);
  m.def("HeldStates", &HeldStates, "system"_a, "context"_a, "port"_a);
  m.def("BreakLoop", &BreakLoop, "periodic_map"_a, "held"_a);
  m.def("BreakLoopAt", &BreakLoopAt, "system"_a, "context"_a, "port"_a, "period_s"_a,
        "options"_a = PeriodicMapOptions{}, py::call_guard<py::gil_scoped_release>());
  m.def(
      "FrequencyResponse",
      [](const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D, const Vector& omega,
         double period_s) { return Stack(FrequencyResponse(A, B, C, D, omega, period_s)); },
      "A"_a, "B"_a, "C"_a, "D"_a, "omega_rad_s"_a, "period_s"_a = 0.0,
      "G at every w, continuous (period_s = 0) or discrete: an array (len(w), outputs, inputs)");
  m.def(
      "FrequencyResponse",
      [](const LinearModel& model, const Vector& omega) {
        return Stack(FrequencyResponse(model, omega));
      },
      "model"_a, "omega_rad_s"_a);
  py::class_<Bode>(m, "Bode")
      .def_readonly("omega_rad_s", &Bode::omega_rad_s)
      .def_readonly("magnitude_db", &Bode::magnitude_db)
      .def_readonly("phase_deg", &Bode::phase_deg);
  m.def(
      "BodeOf",
      [](const LoopTransfer& loop, const Vector& omega, int output, int input) {
        return BodeOf(loop.At(omega), omega, output, input);
      },
      "loop"_a, "omega_rad_s"_a, "output"_a = 0, "input"_a = 0, "Bode data of one entry of L");
  m.def("LogFrequencies", &LogFrequencies, "low_rad_s"_a, "high_rad_s"_a, "n"_a);

  py::class_<MarginOptions>(m, "MarginOptions")
      .def(py::init<>())
      .def_readwrite("lowest_rad_s", &MarginOptions::lowest_rad_s)
      .def_readwrite("num_frequencies", &MarginOptions::num_frequencies);
  py::class_<LoopMargins>(m, "LoopMargins")
      .def_readonly("gain_margin", &LoopMargins::gain_margin)
      .def_readonly("gain_reduction_margin", &LoopMargins::gain_reduction_margin)
      .def_readonly("phase_crossover_rad_s", &LoopMargins::phase_crossover_rad_s)
      .def_readonly("phase_margin_deg", &LoopMargins::phase_margin_deg)
      .def_readonly("gain_crossover_rad_s", &LoopMargins::gain_crossover_rad_s)
      .def_readonly("delay_margin_s", &LoopMargins::delay_margin_s)
      .def_readonly("disk_margin", &LoopMargins::disk_margin)
      .def_readonly("disk_gain_low", &LoopMargins::disk_gain_low)
      .def_readonly("disk_gain_high", &LoopMargins::disk_gain_high)
      .def_readonly("disk_phase_deg", &LoopMargins::disk_phase_deg)
      .def_readonly("closed_loop_stable", &LoopMargins::closed_loop_stable);
  m.def("Margins", &Margins, "loop"_a, "options"_a = MarginOptions{});
  py::class_<DiskMargin>(m, "DiskMargin")
      .def_readonly("alpha", &DiskMargin::alpha)
      .def_readonly("gain_low", &DiskMargin::gain_low)
      .def_readonly("gain_high", &DiskMargin::gain_high)
      .def_readonly("phase_deg", &DiskMargin::phase_deg)
      .def_readonly("worst_rad_s", &DiskMargin::worst_rad_s);
  m.def("MimoDiskMargin", &MimoDiskMargin, "loop"_a, "options"_a = MarginOptions{});
}

void BindExperimentLoop(py::module_& m) {
  py::class_<LoopAnalysisOptions>(m, "LoopAnalysisOptions")
      .def(py::init<>())
      .def_readwrite("at_s", &LoopAnalysisOptions::at_s)
      .def_readwrite("min_share", &LoopAnalysisOptions::min_share)
      .def_readwrite("differences", &LoopAnalysisOptions::differences)
      .def_readwrite("margins", &LoopAnalysisOptions::margins);
  py::class_<LoopAnalysis>(m, "LoopAnalysis")
      .def_readonly("at_s", &LoopAnalysis::at_s)
      .def_readonly("map", &LoopAnalysis::map)
      .def_readonly("modes", &LoopAnalysis::modes)
      .def_readonly("stability", &LoopAnalysis::stability)
      .def_readonly("loop", &LoopAnalysis::loop)
      .def_readonly("joints", &LoopAnalysis::joints)
      .def_readonly("mimo", &LoopAnalysis::mimo)
      .def_readonly("with_one_more_sample", &LoopAnalysis::with_one_more_sample)
      .def_readonly("notes", &LoopAnalysis::notes);
  m.def("AnalyzeExperimentLoop", &AnalyzeExperimentLoop, "scenario"_a, "variant"_a,
        "options"_a = ExperimentOptions{}, "analysis"_a = LoopAnalysisOptions{},
        py::call_guard<py::gil_scoped_release>());
  m.def(
      "SetNumberField",
      [](ExperimentOptions options, const std::string& path, double value) {
        SetNumberField(options, path, value);
        return options;
      },
      "options"_a, "path"_a, "value"_a,
      "a copy of `options` with the number field `path` ('controller.k1', 'controller.k1[0]') set");
}

}  // namespace

void BindAnalysis(py::module_& m) {
  BindLinearize(m);
  BindLoops(m);
  BindExperimentLoop(m);
}

}  // namespace blocksim::python
