// Tuning (framework/analysis/tune.h, diagrams/tuning.h, tuning_database.h): Tune with a Python
// objective, and the tuning-file front end, whose runs go on in C++ with the GIL released. A
// search's records come back as numpy arrays too.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "diagrams/tuning_database.h"
#include "framework/analysis/tune.h"
#include "python/src/bindings.h"

namespace blocksim::python {

namespace {

// What a Python objective returns: a TuneEvaluation, a number (feasible), or (objective,
// constraint).
TuneEvaluation EvaluationOf(const py::object& value) {
  if (py::isinstance<TuneEvaluation>(value)) return value.cast<TuneEvaluation>();
  if (py::isinstance<py::tuple>(value)) {
    const auto t = value.cast<py::tuple>();
    if (t.size() != 2)
      throw py::type_error("Tune: an objective's tuple is (objective, constraint)");
    return TuneEvaluation{t[0].cast<double>(), t[1].cast<double>(), ""};
  }
  return TuneEvaluation{value.cast<double>(), 0, ""};
}

// The records' values (records × parameters) and one number per record.
py::array_t<double> RecordValues(const TuneResult& r) {
  const py::ssize_t n = static_cast<py::ssize_t>(r.records.size());
  const py::ssize_t p = n ? static_cast<py::ssize_t>(r.records[0].values.size()) : 0;
  py::array_t<double> out({n, p});
  auto view = out.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k)
    for (py::ssize_t i = 0; i < p; ++i) view(k, i) = r.records[k].values[i];
  return out;
}
template <class F>
py::array_t<double> PerRecord(const TuneResult& r, F f) {
  py::array_t<double> out(static_cast<py::ssize_t>(r.records.size()));
  auto view = out.mutable_unchecked<1>();
  for (std::size_t k = 0; k < r.records.size(); ++k)
    view(static_cast<py::ssize_t>(k)) = f(r.records[k]);
  return out;
}

void BindTune(py::module_& m) {
  py::class_<TuneParameter>(m, "TuneParameter")
      .def(py::init([](std::string name, double lower, double upper, bool log_scale) {
             return TuneParameter{std::move(name), lower, upper, log_scale};
           }),
           "name"_a, "lower"_a, "upper"_a, "log_scale"_a = false)
      .def_readwrite("name", &TuneParameter::name)
      .def_readwrite("lower", &TuneParameter::lower)
      .def_readwrite("upper", &TuneParameter::upper)
      .def_readwrite("log_scale", &TuneParameter::log_scale)
      .def("Validate", &TuneParameter::Validate);
  py::enum_<TuneAlgorithm>(m, "TuneAlgorithm")
      .value("kDirectL", TuneAlgorithm::kDirectL)
      .value("kCrs2", TuneAlgorithm::kCrs2)
      .value("kIsres", TuneAlgorithm::kIsres)
      .value("kCobyla", TuneAlgorithm::kCobyla)
      .value("kBobyqa", TuneAlgorithm::kBobyqa)
      .value("kSbplx", TuneAlgorithm::kSbplx);
  py::class_<TuneStage>(m, "TuneStage")
      .def(py::init([](TuneAlgorithm a, int evaluations) {
             return TuneStage{a, evaluations};
           }),
           "algorithm"_a, "evaluations"_a)
      .def_readwrite("algorithm", &TuneStage::algorithm)
      .def_readwrite("evaluations", &TuneStage::evaluations);
  py::class_<TuneOptions>(m, "TuneOptions")
      .def(py::init<>())
      .def_readwrite("global_stage", &TuneOptions::global)
      .def_readwrite("local_stage", &TuneOptions::local)
      .def_readwrite("seed", &TuneOptions::seed)
      .def_readwrite("constrained", &TuneOptions::constrained)
      .def_readwrite("local_step", &TuneOptions::local_step)
      .def_readwrite("local_tolerance", &TuneOptions::local_tolerance)
      .def("Validate", &TuneOptions::Validate);
  py::class_<TuneEvaluation>(m, "TuneEvaluation")
      .def(py::init([](double objective, double constraint, std::string note) {
             return TuneEvaluation{objective, constraint, std::move(note)};
           }),
           "objective"_a, "constraint"_a = 0.0, "note"_a = "")
      .def_readonly("objective", &TuneEvaluation::objective)
      .def_readonly("constraint", &TuneEvaluation::constraint)
      .def_readonly("note", &TuneEvaluation::note)
      .def("Feasible", &TuneEvaluation::Feasible);
  py::class_<TuneRecord>(m, "TuneRecord")
      .def_readonly("index", &TuneRecord::index)
      .def_readonly("stage", &TuneRecord::stage)
      .def_readonly("values", &TuneRecord::values)
      .def_readonly("evaluation", &TuneRecord::evaluation);
  py::class_<TuneResult>(m, "TuneResult")
      .def_readonly("records", &TuneResult::records)
      .def_readonly("best", &TuneResult::best)
      .def("Found", &TuneResult::Found)
      .def("Best", &TuneResult::Best, py::return_value_policy::reference_internal)
      .def("values", &RecordValues, "the candidates, records × parameters")
      .def("objectives",
           [](const TuneResult& r) {
             return PerRecord(r, [](const TuneRecord& x) { return x.evaluation.objective; });
           })
      .def("constraints",
           [](const TuneResult& r) {
             return PerRecord(r, [](const TuneRecord& x) { return x.evaluation.constraint; });
           })
      .def("feasible", [](const TuneResult& r) {
        return PerRecord(r,
                         [](const TuneRecord& x) { return x.evaluation.Feasible() ? 1.0 : 0.0; });
      });
  m.def("TuneAlgorithmNames", [] {
    std::vector<std::string> names;
    for (const auto& [a, n] : TuneAlgorithmNames()) names.emplace_back(n);
    return names;
  });
  m.def(
      "Tune",
      [](const std::vector<TuneParameter>& parameters, py::function objective,
         const TuneOptions& options, py::object on_record) {
        // The optimizer runs without the GIL; the Python objective takes it for each call.
        // A Python exception leaves as a C++ one: Tune keeps it until the optimizer returns,
        // when the GIL is not held, which a Python error object must not outlive.
        const TuneObjective f = [&objective](int index, const std::vector<double>& values) {
          py::gil_scoped_acquire gil;
          try {
            return EvaluationOf(objective(index, values));
          } catch (const py::error_already_set& e) {
            throw std::runtime_error(e.what());
          }
        };
        std::function<void(const TuneResult&)> report;
        if (!on_record.is_none()) {
          report = [&on_record](const TuneResult& r) {
            py::gil_scoped_acquire gil;
            try {
              on_record(r);
            } catch (const py::error_already_set& e) {
              throw std::runtime_error(e.what());
            }
          };
        }
        py::gil_scoped_release release;
        return Tune(parameters, f, options, report);
      },
      "parameters"_a, "objective"_a, "options"_a = TuneOptions{}, "on_record"_a = py::none(),
      "objective(index, values) returns a TuneEvaluation, a number (feasible) or (objective, "
      "constraint); feasible when constraint <= 0");
}

void BindTuningFile(py::module_& m) {
  py::enum_<TuneMetric>(m, "TuneMetric")
      .value("kRms", TuneMetric::kRms)
      .value("kLogRms", TuneMetric::kLogRms)
      .value("kMaxError", TuneMetric::kMaxError);
  py::class_<TuningParameter, TuneParameter>(m, "TuningParameter")
      .def_readonly("relative", &TuningParameter::relative);
  py::class_<TuningRun>(m, "TuningRun")
      .def_readonly("scenario", &TuningRun::scenario)
      .def_readonly("sample_index", &TuningRun::sample_index)
      .def_readonly("seed", &TuningRun::seed)
      .def_readonly("rms_rad", &TuningRun::rms_rad)
      .def_readonly("max_abs_error_rad", &TuningRun::max_abs_error_rad)
      .def_readonly("diverged", &TuningRun::diverged)
      .def_readonly("stop_time_s", &TuningRun::stop_time_s)
      .def_readonly("reason", &TuningRun::reason)
      .def_readonly("wall_s", &TuningRun::wall_s);
  py::class_<TuningLoop>(m, "TuningLoop")
      .def_readonly("scenario", &TuningLoop::scenario)
      .def_readonly("loop_radius", &TuningLoop::loop_radius)
      .def_readonly("delay_margin_s", &TuningLoop::delay_margin_s)
      .def_readonly("disk_margin", &TuningLoop::disk_margin)
      .def_readonly("error", &TuningLoop::error)
      .def_readonly("wall_s", &TuningLoop::wall_s);
  py::class_<LoopBounds>(m, "LoopBounds")
      .def(py::init<>())
      .def_readwrite("at_s", &LoopBounds::at_s)
      .def_readwrite("scenarios", &LoopBounds::scenarios)
      .def_readwrite("max_spectral_radius", &LoopBounds::max_spectral_radius)
      .def_readwrite("min_delay_margin_s", &LoopBounds::min_delay_margin_s)
      .def_readwrite("min_disk_margin", &LoopBounds::min_disk_margin)
      .def("Any", &LoopBounds::Any);
  py::class_<TuningFile>(m, "TuningFile")
      .def_readwrite("loop", &TuningFile::loop)
      .def_readonly("parameters", &TuningFile::parameters)
      .def_readwrite("options", &TuningFile::options)
      .def_readonly("metric", &TuningFile::metric)
      .def_readonly("validate_scenarios", &TuningFile::validate_scenarios)
      .def_property_readonly("variants", [](const TuningFile& t) { return t.study.variants; })
      .def_property_readonly("scenarios", [](const TuningFile& t) { return t.study.scenarios; })
      .def_property_readonly("samples_per_cell",
                             [](const TuningFile& t) { return t.study.samples_per_cell; })
      .def_property_readonly("sensors", [](const TuningFile& t) { return t.study.sensors; })
      .def_property_readonly("database", [](const TuningFile& t) { return t.study.database; })
      .def_property_readonly("statistic", [](const TuningFile& t) { return t.statistic.Name(); })
      .def("GainsFileName", &TuningFile::GainsFileName, "variant"_a)
      .def("Identity", &TuningFile::Identity);
  m.def("LoadTuningFile", &LoadTuningFile, "path"_a);
  m.def("ParseTuningFile", &ParseTuningFile, "text"_a, "source"_a);
  m.def("TunedGainsFileName", &TunedGainsFileName, "sensors"_a, "variant"_a);
  m.def(
      "CandidateOptions",
      [](const TuningFile& t, const std::vector<double>& values, std::uint64_t seed) {
        SampledPlant sampled;
        return CandidateOptions(t, values, seed, &sampled);
      },
      "tuning"_a, "values"_a, "seed"_a);
  m.def("RunEvaluationSet", &RunEvaluationSet, "tuning"_a, "variant"_a, "values"_a, "threads"_a = 0,
        py::call_guard<py::gil_scoped_release>());
  m.def("Score", &Score, "tuning"_a, "runs"_a, "loops"_a = std::vector<TuningLoop>{});
  m.def("AnalyzeCandidateLoops", &AnalyzeCandidateLoops, "tuning"_a, "variant"_a, "values"_a,
        py::call_guard<py::gil_scoped_release>());
  m.def("GainsYaml", &GainsYaml, "tuning"_a, "values"_a, "header"_a = "");
  m.def(
      "TuneVariant",
      [](const TuningFile& tuning, Variant variant, int threads, const std::string& database) {
        py::gil_scoped_release release;
        std::unique_ptr<TuningDatabase> db;
        if (!database.empty()) db = std::make_unique<TuningDatabase>(database, tuning);
        return TuneVariant(tuning, variant, ThreadsRunner(tuning, threads), db.get());
      },
      "tuning"_a, "variant"_a, "threads"_a = 0, "database"_a = "",
      "the tuning file's search for one variant, its runs in C++ on `threads` threads; with a "
      "database, stored evaluations are read back and new ones stored");
  m.def(
      "ValidateCandidate",
      [](const TuningFile& tuning, Variant variant, const std::vector<double>& values,
         std::int64_t samples, int threads) {
        return ValidateCandidate(tuning, variant, values, samples, ThreadsRunner(tuning, threads),
                                 nullptr);
      },
      "tuning"_a, "variant"_a, "values"_a, "samples"_a, "threads"_a = 0,
      py::call_guard<py::gil_scoped_release>());
}

}  // namespace

void BindTuning(py::module_& m) {
  BindTune(m);
  BindTuningFile(m);
}

}  // namespace blocksim::python
