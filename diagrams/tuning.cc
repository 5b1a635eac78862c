#include "diagrams/tuning.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "diagrams/loop_analysis.h"
#include "framework/format.h"
#include "framework/random.h"
#include "framework/yaml_fields.h"

namespace blocksim {

const NameTable<TuneMetric>& TuneMetricNames() {
  static const NameTable<TuneMetric> names = {{TuneMetric::kRms, "rms"},
                                              {TuneMetric::kLogRms, "log_rms"},
                                              {TuneMetric::kMaxError, "max_error"}};
  return names;
}

std::string TuneStatistic::Name() const {
  switch (kind) {
    case Kind::kMean:
      return "mean";
    case Kind::kMax:
      return "max";
    case Kind::kPercentile:
      return "p" + FormatNumber(percentile);
  }
  return "mean";
}

TuneStatistic TuneStatistic::Parse(const std::string& name) {
  if (name == "mean") return {Kind::kMean, 0};
  if (name == "max") return {Kind::kMax, 0};
  if (name.size() > 1 && name[0] == 'p') {
    char* end = nullptr;
    const double p = std::strtod(name.c_str() + 1, &end);
    if (*end == '\0' && p > 0 && p < 100) return {Kind::kPercentile, p};
  }
  throw std::invalid_argument("unknown statistic '" + name +
                              "' (valid: mean, max, pNN with 0 < NN < 100, e.g. p90)");
}

double TuneStatistic::Of(std::vector<double> values) const {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  for (double v : values)
    if (std::isnan(v)) return v;
  switch (kind) {
    case Kind::kMean:
      return std::accumulate(values.begin(), values.end(), 0.0) /
             static_cast<double>(values.size());
    case Kind::kMax:
      return *std::max_element(values.begin(), values.end());
    case Kind::kPercentile:
      return Quantile(std::move(values), percentile / 100);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::pair<std::string, std::string>> TuningFile::Identity() const {
  std::vector<std::pair<std::string, std::string>> identity = study.Identity();
  // Unlike a study's, a tuning's evaluation set is fixed: each stored objective is over its runs.
  identity.emplace_back("samples_per_cell", std::to_string(study.samples_per_cell));
  std::ostringstream parameters;
  for (const TuningParameter& p : this->parameters) {
    parameters << p.name << " [" << FormatNumber(p.lower) << ", " << FormatNumber(p.upper) << "]"
               << (p.log_scale ? " log" : "") << (p.relative ? " relative" : "") << "; ";
  }
  auto stage = [](const TuneStage& s) {
    return std::string(NameOf(TuneAlgorithmNames(), s.algorithm)) + " " +
           std::to_string(s.evaluations);
  };
  identity.emplace_back("parameters", parameters.str());
  identity.emplace_back("global", stage(options.global));
  identity.emplace_back("local", stage(options.local) + " step " +
                                     FormatNumber(options.local_step) + " tolerance " +
                                     FormatNumber(options.local_tolerance));
  identity.emplace_back("objective",
                        std::string(NameOf(TuneMetricNames(), metric)) + " " + statistic.Name());
  if (loop.Any()) {  // absent without bounds: a tuning without them keeps its identity
    std::ostringstream bounds;
    bounds << "at " << FormatNumber(loop.at_s) << " on";
    for (const std::string& scenario : loop.scenarios) bounds << " " << scenario;
    bounds << "; spectral radius <= " << FormatNumber(loop.max_spectral_radius)
           << "; delay margin >= " << FormatNumber(loop.min_delay_margin_s)
           << "; disk margin >= " << FormatNumber(loop.min_disk_margin);
    identity.emplace_back("loop", bounds.str());
  }
  return identity;
}

bool LoopBounds::Any() const {
  return !std::isnan(max_spectral_radius) || !std::isnan(min_delay_margin_s) ||
         !std::isnan(min_disk_margin);
}

std::string TunedGainsFileName(const std::string& sensors, Variant variant) {
  return sensors + "_" + VariantName(variant) + ".yaml";
}

std::string TuningFile::GainsFileName(Variant variant) const {
  return TunedGainsFileName(study.sensors, variant);
}

std::vector<TuneParameter> TuningFile::SearchSpace() const {
  return {parameters.begin(), parameters.end()};
}

namespace {

// Sets `p` to `value` in `options` (which hold the study's controller: a relative parameter's
// nominal values).
void Apply(const TuningParameter& p, double value, ExperimentOptions& options) {
  if (!p.relative) {
    SetNumberField(options, p.name, value);
    return;
  }
  const std::size_t bracket = p.name.find('[');
  const std::string field = p.name.substr(0, bracket);
  const NumberFieldValue nominal = GetNumberField(options, field);
  if (nominal.scalar) {
    SetNumberField(options, field, nominal.value[0] * value);
    return;
  }
  for (Eigen::Index j = 0; j < nominal.value.size(); ++j) {
    const std::string entry = field + "[" + std::to_string(j) + "]";
    if (bracket == std::string::npos || entry == p.name)
      SetNumberField(options, entry, nominal.value[j] * value);
  }
}

// A stage's largest budget: 10⁵ evaluations of even one 1 s run is more than a day.
constexpr int kMaxEvaluations = 100000;

class TuningReader {
 public:
  explicit TuningReader(const YamlFile& file) : file_(file) {}

  // parameters: a list of {name, lower, upper, log}; each name an ExperimentOptions number field
  // of the controller or the chain, its bounds within that field's limits.
  std::vector<TuningParameter> Parameters(const YAML::Node& list, const Study& study) const {
    if (!list.IsSequence() || list.size() == 0)
      file_.Fail(list, "parameters", "must be a non-empty list of {name, lower, upper, log}");
    std::vector<TuningParameter> parameters;
    std::set<std::string> seen;
    SampledPlant unused;
    const ExperimentOptions nominal = StudyRunOptions(study, 0, &unused);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node item = list[i];
      const std::string key = "parameters[" + std::to_string(i) + "]";
      if (!item.IsMap()) file_.Fail(item, key, "must be a map {name, lower, upper, log}");
      file_.CheckKeys(item, key, {"name", "lower", "upper", "log", "relative"});
      for (const char* required : {"name", "lower", "upper"})
        if (!item[required]) file_.Fail(item, key + "." + required, "missing");
      TuningParameter p;
      p.name = file_.Scalar<std::string>(item["name"], key + ".name", "a field's path");
      if (p.name.rfind("controller.", 0) != 0 && p.name.rfind("sensors.", 0) != 0) {
        file_.Fail(item["name"], key + ".name",
                   "'" + p.name +
                       "': only the controller's and the chain's fields are tuned "
                       "(controller.…, sensors.…); the plant is what they must work on");
      }
      if (!seen.insert(p.name).second)
        file_.Fail(item["name"], key + ".name", "'" + p.name + "' is listed twice");
      // A whole field and one of its entries would both set that entry, the second silently.
      const std::string whole = p.name.substr(0, p.name.find('['));
      for (const std::string& other : seen) {
        const bool entry_of = other.rfind(whole + "[", 0) == 0 || other == whole;
        if (other != p.name && entry_of && (other == whole || whole == p.name))
          file_.Fail(item["name"], key + ".name",
                     "'" + p.name + "' overlaps '" + other + "': each entry is tuned once");
      }
      p.lower = file_.Number(item["lower"], key + ".lower");
      p.upper = file_.Number(item["upper"], key + ".upper");
      if (item["log"]) p.log_scale = file_.Scalar<bool>(item["log"], key + ".log", "true or false");
      if (item["relative"])
        p.relative = file_.Scalar<bool>(item["relative"], key + ".relative", "true or false");
      try {
        p.Validate();
      } catch (const std::invalid_argument& e) {
        file_.Fail(item, key, e.what());
      }
      // The field exists, and both bounds are values it may take.
      for (const auto& [bound, value] :
           {std::pair{"lower", p.lower}, std::pair{"upper", p.upper}}) {
        try {
          ExperimentOptions probe = nominal;
          Apply(p, value, probe);
        } catch (const std::invalid_argument& e) {
          const bool unknown = std::string(e.what()).rfind("no number field", 0) == 0;
          file_.Fail(item[unknown ? "name" : bound], key + "." + (unknown ? "name" : bound),
                     e.what());
        }
      }
      // A continuous search sets values between the bounds: an integer field cannot take them.
      try {
        ExperimentOptions probe = nominal;
        Apply(p, std::nextafter(p.lower, p.upper), probe);
      } catch (const std::invalid_argument& e) {
        file_.Fail(item["name"], key + ".name",
                   "'" + p.name + "' is an integer field (" + e.what() +
                       "): a continuous search cannot tune it; sweep it with a study instead");
      }
      parameters.push_back(p);
    }
    return parameters;
  }

  // global: / local: {algorithm, evaluations} (local also step, tolerance).
  void Stage(const YAML::Node& node, const std::string& key, TuneStage& stage,
             TuneOptions* local) const {
    std::vector<std::string> keys = {"algorithm", "evaluations"};
    if (local) keys.insert(keys.end(), {"step", "tolerance"});
    file_.CheckKeys(node, key, keys);
    if (node["algorithm"]) {
      const std::string name =
          file_.Scalar<std::string>(node["algorithm"], key + ".algorithm", "a name");
      try {
        stage.algorithm = ParseName(TuneAlgorithmNames(), name, "algorithm");
      } catch (const std::invalid_argument& e) {
        file_.Fail(node["algorithm"], key + ".algorithm", e.what());
      }
      if (IsGlobal(stage.algorithm) != !local) {
        file_.Fail(node["algorithm"], key + ".algorithm",
                   "'" + name + "' is a " + (local ? "global" : "local") + " algorithm (" + key +
                       ": " + (local ? "cobyla, bobyqa, sbplx" : "direct_l, crs2, isres") + ")");
      }
    }
    if (node["evaluations"]) {
      stage.evaluations =
          file_.Scalar<int>(node["evaluations"], key + ".evaluations", "an integer");
      if (stage.evaluations < 0 || stage.evaluations > kMaxEvaluations)
        file_.Fail(node["evaluations"], key + ".evaluations",
                   "must be from 0 to " + std::to_string(kMaxEvaluations) +
                       " (each runs the whole evaluation set; more would take months)");
    }
    if (!local) return;
    for (auto [name, value] :
         {std::pair{"step", &local->local_step}, std::pair{"tolerance", &local->local_tolerance}}) {
      if (!node[name]) continue;
      *value = file_.Number(node[name], key + "." + name);
      if (!(*value > 0 && *value <= 1))
        file_.Fail(node[name], key + "." + name, "must be in (0, 1] (a fraction of each range)");
    }
  }

  void Objective(const YAML::Node& node, TuningFile& t) const {
    file_.CheckKeys(node, "objective", {"metric", "statistic"});
    if (node["metric"]) {
      const std::string name =
          file_.Scalar<std::string>(node["metric"], "objective.metric", "a name");
      try {
        t.metric = ParseName(TuneMetricNames(), name, "metric");
      } catch (const std::invalid_argument& e) {
        file_.Fail(node["metric"], "objective.metric", e.what());
      }
    }
    if (node["statistic"]) {
      const std::string name =
          file_.Scalar<std::string>(node["statistic"], "objective.statistic", "a name");
      try {
        t.statistic = TuneStatistic::Parse(name);
      } catch (const std::invalid_argument& e) {
        file_.Fail(node["statistic"], "objective.statistic", e.what());
      }
    }
  }

  // A non-empty list of scenario names, none twice.
  std::vector<std::string> Scenarios(const YAML::Node& list, const std::string& key) const {
    if (!list.IsSequence() || list.size() == 0) file_.Fail(list, key, "must be a non-empty list");
    std::vector<std::string> names;
    for (const auto& item : list) {
      const std::string name = file_.Scalar<std::string>(item, key, "a name");
      try {
        ScenarioByName(name);
      } catch (const std::invalid_argument& e) {
        file_.Fail(item, key, e.what());
      }
      if (std::find(names.begin(), names.end(), name) != names.end())
        file_.Fail(item, key, "'" + name + "' is listed twice");
      names.push_back(name);
    }
    return names;
  }

  std::vector<std::string> ValidateScenarios(const YAML::Node& node) const {
    file_.CheckKeys(node, "validate", {"scenarios"});
    if (!node["scenarios"]) file_.Fail(node, "validate.scenarios", "missing");
    return Scenarios(node["scenarios"], "validate.scenarios");
  }

  // loop: {max_spectral_radius, min_delay_margin, min_disk_margin, scenarios, at}, a bound at
  // least.
  LoopBounds Loop(const YAML::Node& node, const Study& study) const {
    file_.CheckKeys(
        node, "loop",
        {"max_spectral_radius", "min_delay_margin", "min_disk_margin", "scenarios", "at"});
    LoopBounds loop;
    for (auto [name, value] : {std::pair{"max_spectral_radius", &loop.max_spectral_radius},
                               std::pair{"min_delay_margin", &loop.min_delay_margin_s},
                               std::pair{"min_disk_margin", &loop.min_disk_margin}}) {
      if (!node[name]) continue;
      *value = file_.Number(node[name], std::string("loop.") + name);
      if (!(*value > 0)) file_.Fail(node[name], std::string("loop.") + name, "must be > 0");
    }
    if (!loop.Any()) {
      file_.Fail(node, "loop",
                 "names no bound (max_spectral_radius, min_delay_margin, min_disk_margin)");
    }
    if (node["at"]) {
      loop.at_s = file_.Number(node["at"], "loop.at");
      if (!(loop.at_s >= 0)) file_.Fail(node["at"], "loop.at", "must be >= 0 (s on the run)");
    }
    loop.scenarios =
        node["scenarios"] ? Scenarios(node["scenarios"], "loop.scenarios") : study.scenarios;
    for (std::size_t i = 0; i < loop.scenarios.size(); ++i) {
      const double duration = ScenarioByName(loop.scenarios[i]).duration_s;
      if (loop.at_s >= duration) {
        file_.Fail(node["at"], "loop.at",
                   FormatNumber(loop.at_s) + " s is past the end of " + loop.scenarios[i] + " (" +
                       FormatNumber(duration) + " s)");
      }
    }
    return loop;
  }

 private:
  const YamlFile& file_;
};

}  // namespace

TuningFile ParseTuningFile(const std::string& text, const std::string& source) {
  const YamlFile file = YamlFile::FromText(text, source);
  const YAML::Node& root = file.root();
  if (!root.IsMap())
    throw std::invalid_argument(source + ": a tuning file is a YAML map of settings");
  TuningFile t;
  t.study =
      ReadStudySettings(file, {"parameters", "objective", "global", "local", "validate", "loop"});
  if (t.study.on_robot())
    file.Fail(root["robot"], "robot", "tuning runs the paper's arm (a robot's study has no chain)");
  if (!root["parameters"]) throw std::invalid_argument(source + ": key 'parameters': missing");
  const TuningReader r(file);
  t.parameters = r.Parameters(root["parameters"], t.study);
  t.options.seed = t.study.seed;
  if (root["global"]) r.Stage(root["global"], "global", t.options.global, nullptr);
  if (root["local"]) r.Stage(root["local"], "local", t.options.local, &t.options);
  try {
    t.options.Validate();
  } catch (const std::invalid_argument& e) {
    file.Fail(root["global"] ? root["global"] : root, "global", e.what());
  }
  if (root["objective"]) r.Objective(root["objective"], t);
  t.validate_scenarios = root["validate"] ? r.ValidateScenarios(root["validate"]) : [] {
    std::vector<std::string> all;
    for (const Scenario& s : AllScenarios()) all.push_back(s.name);
    return all;
  }();
  if (root["loop"]) t.loop = r.Loop(root["loop"], t.study);
  return t;
}

TuningFile LoadTuningFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open tuning file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseTuningFile(text.str(), path);
}

ExperimentOptions CandidateOptions(const TuningFile& tuning, const std::vector<double>& values,
                                   std::uint64_t seed, SampledPlant* sampled) {
  ExperimentOptions options = StudyRunOptions(tuning.study, seed, sampled);
  for (std::size_t i = 0; i < tuning.parameters.size(); ++i)
    Apply(tuning.parameters[i], values.at(i), options);
  return options;
}

std::vector<TuningRun> CandidateRuns::Pending() const {
  std::vector<TuningRun> runs;
  for (const std::string& scenario : scenarios) {
    for (std::int64_t i = 0; i < samples; ++i) {
      TuningRun& r = runs.emplace_back();
      r.scenario = scenario;
      r.sample_index = i;
      r.seed = SampleSeed(base_seed, i);  // one plant in every scenario
    }
  }
  return runs;
}

CandidateRuns EvaluationSet(const TuningFile& tuning, Variant variant,
                            const std::vector<double>& values) {
  return {variant, values, tuning.study.scenarios, tuning.study.samples_per_cell,
          tuning.study.seed};
}

void MakeRun(const TuningFile& tuning, const CandidateRuns& candidate, TuningRun& run) {
  const auto start = std::chrono::steady_clock::now();
  try {
    SampledPlant sampled;
    const RunResult result =
        RunExperiment(ScenarioByName(run.scenario), candidate.variant,
                      CandidateOptions(tuning, candidate.values, run.seed, &sampled));
    run.rms_rad = result.rms_rad;
    run.max_abs_error_rad = result.max_abs_error_rad.maxCoeff();
    run.diverged = result.diverged;
    run.stop_time_s = result.stop_time_s;
    run.reason = result.stop_reason;
  } catch (const std::exception& e) {  // a value the blocks refuse: diverged before it began
    run.rms_rad =
        Vector::Constant(tuning.study.num_joints(), std::numeric_limits<double>::quiet_NaN());
    run.max_abs_error_rad = std::numeric_limits<double>::quiet_NaN();
    run.diverged = true;
    run.stop_time_s = -ExperimentOptions{}.preroll_s;
    run.reason = std::string("error: ") + e.what();
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

CandidateRunner ThreadsRunner(const TuningFile& tuning, int threads) {
  return [&tuning, threads](const CandidateRuns& candidate,
                            const std::function<bool(const TuningRun&)>& skip,
                            const std::function<void(const TuningRun&)>& on_run) {
    std::vector<TuningRun> runs = candidate.Pending();
    const SampleFunction run = [&](std::int64_t k, std::uint64_t) {
      MakeRun(tuning, candidate, runs[k]);
      return SampleOutput{};
    };
    MonteCarloOptions mc;
    mc.num_threads = threads;
    if (skip) mc.skip = [&](std::int64_t k) { return skip(runs[k]); };
    if (on_run) mc.on_result = [&](const MonteCarloResult& m) { on_run(runs[m.index]); };
    std::vector<TuningRun> ran;
    for (const MonteCarloResult& m : RunMonteCarlo(static_cast<std::int64_t>(runs.size()), run, mc))
      ran.push_back(runs[m.index]);
    return ran;
  };
}

std::vector<TuningRun> RunEvaluationSet(const TuningFile& tuning, Variant variant,
                                        const std::vector<double>& values, int threads) {
  return ThreadsRunner(tuning, threads)(EvaluationSet(tuning, variant, values), {}, {});
}

std::vector<TuningLoop> AnalyzeCandidateLoops(const TuningFile& tuning, Variant variant,
                                              const std::vector<double>& values) {
  std::vector<TuningLoop> loops;
  if (!tuning.loop.Any()) return loops;
  SampledPlant sampled;
  ExperimentOptions options = CandidateOptions(tuning, values, tuning.study.seed, &sampled);
  options.plant = tuning.study.plant;  // the nominal plant (the parameters are not the plant's)
  LoopAnalysisOptions analysis;
  analysis.at_s = tuning.loop.at_s;
  for (const std::string& scenario : tuning.loop.scenarios) {
    const auto start = std::chrono::steady_clock::now();
    TuningLoop& loop = loops.emplace_back();
    loop.scenario = scenario;
    try {
      const LoopAnalysis a =
          AnalyzeExperimentLoop(ScenarioByName(scenario), variant, options, analysis);
      loop.loop_radius = a.stability.loop_radius;
      if (a.stability.stable) {  // margins of an unstable loop are none
        loop.delay_margin_s = std::numeric_limits<double>::infinity();
        for (const LoopMargins& j : a.joints)
          loop.delay_margin_s = std::min(loop.delay_margin_s, j.delay_margin_s);
        loop.disk_margin = a.mimo.alpha;
      }
    } catch (const std::exception& e) {
      loop.loop_radius = loop.delay_margin_s = loop.disk_margin =
          std::numeric_limits<double>::quiet_NaN();
      loop.error = e.what();
    }
    loop.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return loops;
}

std::uint64_t ValidationSeed(const TuningFile& tuning) {
  return Mix64(tuning.study.seed ^ 0x76616c6964617465);  // "validate"
}

namespace {
std::string Short(double value) {  // six digits: a radius near 1 keeps its distance from it
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}
}  // namespace

TuneEvaluation Score(const TuningFile& tuning, const std::vector<TuningRun>& runs,
                     const std::vector<TuningLoop>& loops) {
  const ExperimentOptions defaults;
  TuneEvaluation e;
  e.constraint = -std::numeric_limits<double>::infinity();
  std::vector<double> metrics;
  int diverged = 0;
  for (const TuningRun& r : runs) {
    double metric = 0;
    switch (tuning.metric) {
      case TuneMetric::kRms:
        metric = r.rms_rad.mean();
        break;
      case TuneMetric::kLogRms:
        metric = r.rms_rad.array().log10().mean();
        break;
      case TuneMetric::kMaxError:
        metric = r.max_abs_error_rad;
        break;
    }
    metrics.push_back(metric);
    const double duration = ScenarioByName(r.scenario).duration_s;
    const double margin = r.diverged ? (duration - r.stop_time_s) / (duration + defaults.preroll_s)
                                     : r.max_abs_error_rad / defaults.divergence_error_rad - 1;
    e.constraint = std::max(e.constraint, std::isnan(margin) ? 1.0 : margin);
    if (r.diverged && diverged++ == 0) {
      e.note = r.scenario + " sample " + std::to_string(r.sample_index) + ": " + r.reason;
    }
  }
  if (diverged > 1) e.note += " (and " + std::to_string(diverged - 1) + " more)";
  e.objective = tuning.statistic.Of(metrics);
  const LoopBounds& bounds = tuning.loop;
  for (const TuningLoop& loop : loops) {
    std::vector<std::pair<double, std::string>> shortfalls;  // (constraint, what is wrong)
    if (!loop.error.empty()) {
      shortfalls.emplace_back(1.0, "no loop analysis: " + loop.error);
    } else {
      if (!std::isnan(bounds.max_spectral_radius)) {
        shortfalls.emplace_back(loop.loop_radius / bounds.max_spectral_radius - 1,
                                "spectral radius " + Short(loop.loop_radius) + " > " +
                                    Short(bounds.max_spectral_radius));
      }
      if (!std::isnan(bounds.min_delay_margin_s)) {
        shortfalls.emplace_back(1 - loop.delay_margin_s / bounds.min_delay_margin_s,
                                "delay margin " + Short(loop.delay_margin_s) + " s < " +
                                    Short(bounds.min_delay_margin_s) + " s");
      }
      if (!std::isnan(bounds.min_disk_margin)) {
        shortfalls.emplace_back(
            1 - loop.disk_margin / bounds.min_disk_margin,
            "disk margin " + Short(loop.disk_margin) + " < " + Short(bounds.min_disk_margin));
      }
    }
    for (const auto& [shortfall, what] : shortfalls) {
      e.constraint = std::max(e.constraint, std::isnan(shortfall) ? 1.0 : shortfall);
      if (shortfall > 0) e.note += (e.note.empty() ? "" : "; ") + loop.scenario + " loop: " + what;
    }
  }
  return e;
}

namespace {

// The tuned fields as nested maps ("controller.laws.rho3.gain" → controller: {laws: {rho3: …}}).
struct FieldTree {
  std::map<std::string, FieldTree> children;
  NumberFieldValue leaf;

  void Emit(YAML::Emitter& out) const {
    if (children.empty()) {
      if (leaf.scalar) {
        out << leaf.value[0];
        return;
      }
      out << YAML::Flow << YAML::BeginSeq;
      for (Eigen::Index j = 0; j < leaf.value.size(); ++j) out << leaf.value[j];
      out << YAML::EndSeq;
      return;
    }
    out << YAML::BeginMap;
    for (const auto& [name, child] : children) {
      out << YAML::Key << name << YAML::Value;
      child.Emit(out);
    }
    out << YAML::EndMap;
  }
};

}  // namespace

std::string GainsYaml(const TuningFile& tuning, const std::vector<double>& values,
                      const std::string& header) {
  SampledPlant unused;
  const ExperimentOptions options = CandidateOptions(tuning, values, 0, &unused);
  FieldTree root;
  for (const TuningParameter& p : tuning.parameters) {
    const std::string field = p.name.substr(0, p.name.find('['));  // a per-joint field whole
    FieldTree* node = &root;
    std::istringstream parts(field);
    for (std::string part; std::getline(parts, part, '.');) node = &node->children[part];
    node->leaf = GetNumberField(options, field);
  }
  YAML::Emitter out;
  out.SetDoublePrecision(17);  // read back, the very values evaluated
  root.Emit(out);
  std::string text;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) text += "# " + line + "\n";
  return text + out.c_str() + "\n";
}

}  // namespace blocksim
