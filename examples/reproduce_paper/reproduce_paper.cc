// Reproduces the paper's experiments on the simulated Scorbot: every controller variant on
// every scenario, in parallel threads; prints Tables 3 and 4 beside the paper's, and writes
// summary.csv, report.md, per-run logs, figures (gnuplot) and the variant diagrams (Graphviz).
//   build/examples/reproduce_paper --out out --plant analytic
//   build/examples/reproduce_paper --print-params > my.yaml; (edit) ...; --params my.yaml
// The runs (paper_runs.h), the tables and files (paper_report.h) and the figures
// (paper_figures.h) are in their own files; this one is the wiring.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "diagrams/params_files.h"
#include "diagrams/tuning.h"
#include "examples/common/command_line.h"
#include "examples/common/external_tools.h"
#include "examples/common/text_output.h"
#include "examples/reproduce_paper/paper_figures.h"
#include "examples/reproduce_paper/paper_report.h"
#include "framework/analysis/job_pool.h"

namespace fs = std::filesystem;
using namespace blocksim;

namespace {

struct Settings {
  std::string out = "out";
  std::string only;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string integrator = "rk4";
  std::string plant = "simbody";
  // RK45's tolerances here: the loosest bench/integrator_study found to keep the paper runs' RMS
  // errors where docs/performance.md says (AF_DSC within 1e-3 of RK4 at 10 kHz).
  double rtol = 1e-6, atol = 1e-12;
  int log_every = 10;  // write every 10th sample (100 Hz) to logs/; 1 writes all
  std::string sensors = "ideal";  // the measurement chain (diagrams/measurement_chain.h)
  std::uint64_t seed = 0;         // the sensor noise's
  std::string params;             // a params file (diagrams/params_files.h)
  std::string tuned_gains;        // a folder of SENSORS_VARIANT.yaml (examples/tune_gains)
  bool print_params = false;
};

// The options in force: the params file's (else CONTROL.md's with this program's defaults),
// then every value given on the command line.
ExperimentOptions OptionsInForce(Settings& s, const CommandLine& app) {
  ExperimentOptions options;
  const bool file = !s.params.empty();
  if (file) ReadExperimentParams(s.params, &options);
  auto given = [&](const char* flag) { return !file || app.Given(flag); };
  if (given("--plant")) options.backend = ParseArmBackend(s.plant);
  s.plant = NameOf(ArmBackendNames(), options.backend);
  if (given("--integrator")) options.simulator.scheme = ParseIntegrationScheme(s.integrator);
  s.integrator = ToString(options.simulator.scheme);
  if (given("--rtol")) options.simulator.rk45.rtol = s.rtol;
  if (given("--atol")) options.simulator.rk45.atol = s.atol;
  if (given("--seed")) options.random_seed = s.seed;
  s.seed = options.random_seed;
  if (!given("--sensors")) s.sensors = options.sensors.EffectsName();
  options.sensors = options.sensors.SwitchedTo(s.sensors);
  options.estimates_log_period_s = s.log_every * options.controller.period_s;
  options.w2_log_period_s = options.estimates_log_period_s;
  Rk45Integrator check(options.simulator.rk45);  // rejects a bad tolerance now
  return options;
}

void AddOptions(CommandLine& app, Settings& s) {
  app.Add("--out", s.out, "output folder").ShowDefault();
  app.Add("--only", s.only, "SCENARIO or SCENARIO,VARIANT (default: all 20 runs)");
  app.Add("--jobs", s.jobs, "parallel runs (default: number of cores)").ShowDefault();
  app.Add("--integrator", s.integrator, JoinNames(IntegrationSchemeNames())).ShowDefault();
  app.Add("--plant", s.plant, JoinNames(ArmBackendNames())).ShowDefault();
  app.Add("--rtol", s.rtol, "RK45 relative tolerance").Check(cli::kPositive).ShowDefault();
  app.Add("--atol", s.atol, "RK45 absolute tolerance").Check(cli::kPositive).ShowDefault();
  app.Add("--log-every", s.log_every, "write every Nth 1 kHz sample to logs/").ShowDefault();
  std::string effects;
  for (const SensorEffect& e : SensorEffects())
    effects += std::string(", ") + e.name + " (" + e.what + ")";
  app.Add("--sensors", s.sensors,
          "ideal (CONTROL.md: q, qdot, i exact) | realistic (every effect) | a comma-separated "
          "list of effects:" +
              effects.substr(1))
      .ShowDefault();
  app.Add("--seed", s.seed, "seed of the sensor noise (0 to 2^64 - 1)")
      .Check(cli::kUnsigned)
      .ShowDefault();
  app.Add("--params", s.params,
          "a params file (YAML, as --print-params writes): the experiment's values in place of "
          "CONTROL.md's; options given here still win");
  app.Add("--tuned-gains", s.tuned_gains,
          "a folder of gains tuned for the chain (tune_gains' SENSORS_VARIANT.yaml, e.g. "
          "studies/gains): each variant runs the tables with its own, beside the chain with "
          "the gains in force");
  app.AddFlag("--print-params", s.print_params,
              "write the values in force as YAML to stdout and exit");
}

// What the runs produce, kept for the tables and figures.
struct Results {
  std::vector<RunResult> runs;
  std::vector<std::string> errors;
  std::vector<Log> report_logs;  // what logs/ holds
  std::vector<fs::path> missing_diagrams;
  double runs_s = 0;
};

// Writes the controller diagrams' .dot files (drawn once the runs are under way).
std::vector<fs::path> WriteDiagramSources(const fs::path& out, const ControllerParams& params) {
  std::vector<fs::path> dots;
  for (Variant v : AllVariants()) {
    dots.push_back(out / "diagrams" / (VariantName(v) + ".dot"));
    WriteFileAtomically(dots.back(), MakeController(v, params)->GetGraphvizString());
  }
  return dots;
}

// Runs every job on the pool; the thread that finishes the last run of a figure writes its data
// and queues it to gnuplot, which draws it while the threads go on. The job after the last run
// lays out the controller diagrams (Graphviz), on the first thread without a run left.
void RunAll(const Settings& s, const ExperimentOptions& options,
            const std::map<Variant, ExperimentOptions>& tuned, const std::vector<Job>& jobs,
            const std::vector<Figure>& figures, const std::vector<fs::path>& dots, Results& r) {
  const fs::path out(s.out);
  const ArmModel& arm = options.plant.arm;
  const TwoLinkKinematics kinematics(arm.links[0].length_m, arm.links[1].length_m);
  r.runs.resize(jobs.size());
  r.errors.resize(jobs.size());
  r.report_logs.resize(jobs.size());
  RunLogs logs;
  for (std::size_t k = 0; k < jobs.size(); ++k) logs[jobs[k].Name()] = &r.report_logs[k];
  std::vector<std::vector<std::size_t>> figures_of_run(jobs.size());
  std::vector<std::atomic<int>> runs_left(figures.size());
  for (std::size_t f = 0; f < figures.size(); ++f) {
    const std::vector<std::string> runs = figures[f].Runs();
    for (std::size_t k = 0; k < jobs.size(); ++k)
      if (std::count(runs.begin(), runs.end(), jobs[k].Name())) figures_of_run[k].push_back(f);
    runs_left[f] = static_cast<int>(runs.size());
  }
  GnuplotPipe gnuplot;
  std::atomic<std::size_t> done{0};
  std::mutex print;
  const auto start = std::chrono::steady_clock::now();
  RunJobs(jobs.size() + 1, s.jobs, [&](std::size_t k) {
    if (k == jobs.size()) {
      r.missing_diagrams = DrawDiagrams(dots);
      return;
    }
    try {
      ExperimentOptions job_options = jobs[k].tuned ? tuned.at(jobs[k].variant) : options;
      job_options.sensors = options.sensors.SwitchedTo(jobs[k].sensors);
      r.runs[k] = RunExperiment(*jobs[k].scenario, jobs[k].variant, job_options);
      const RunResult& run = r.runs[k];
      r.report_logs[k] = ReportLog(run, kinematics, s.log_every);
      WriteCsv((out / "logs" / (jobs[k].Name() + ".csv")).string(), {&r.report_logs[k]});
      std::lock_guard<std::mutex> lock(print);
      const std::string chain =
          jobs[k].main ? (jobs[k].tuned ? " (tuned gains)" : "") : " (" + jobs[k].sensors + ")";
      std::fprintf(stderr,
                   "[%2zu/%zu] %-11s %-10s%s simulated %5.1f s in %6.2f s wall, %lld derivative "
                   "evaluations%s\n",
                   ++done, jobs.size(), run.scenario.c_str(), run.variant.c_str(), chain.c_str(),
                   run.stop_time_s + options.preroll_s, run.wall_s,
                   static_cast<long long>(run.integrator.derivative_evaluations),
                   run.diverged ? (" - " + run.stop_reason).c_str() : "");
    } catch (const std::exception& e) {
      r.errors[k] = e.what();
      return;
    }
    try {
      for (std::size_t f : figures_of_run[k])
        if (--runs_left[f] == 0)
          gnuplot.Draw(WriteFigure(out, logs, figures[f]), figures[f].Png(out));
    } catch (const std::exception& e) {
      r.errors[k] = e.what();
    }
  });
  gnuplot.Finish();
  r.runs_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// summary.csv, report.md and the tables on stdout; warnings for what could not be drawn.
// The options of each variant's runs with tuned gains: its gains file over the options in force.
std::map<Variant, ExperimentOptions> TunedOptions(const Settings& s,
                                                  const ExperimentOptions& options) {
  std::map<Variant, ExperimentOptions> tuned;
  if (s.tuned_gains.empty()) return tuned;
  if (!fs::is_directory(s.tuned_gains))
    throw std::invalid_argument("--tuned-gains '" + s.tuned_gains + "': not a folder");
  for (Variant v : AllVariants()) {
    const fs::path file = fs::path(s.tuned_gains) / TunedGainsFileName(s.sensors, v);
    if (!fs::exists(file)) {
      throw std::invalid_argument(
          "--tuned-gains: no " + file.string() +
          " (tune_gains writes one per "
          "variant and chain; is --sensors the chain they were tuned for?)");
    }
    ExperimentOptions o = options;
    ReadExperimentParams(file.string(), &o);
    tuned[v] = o;
  }
  return tuned;
}

void WriteOutputs(const Settings& s, const ExperimentOptions& options, const std::vector<Job>& jobs,
                  const std::vector<Figure>& figures, const Results& r, double total_s) {
  const fs::path out(s.out);
  WriteFileAtomically(out / "summary.csv", SummaryCsv(jobs, r.runs));
  std::vector<std::string> drawn;
  for (const Figure& figure : figures) {
    if (fs::exists(figure.Png(out)))
      drawn.push_back(figure.name);
    else
      std::cerr << "warning: could not draw " << figure.name << " (gnuplot '"
                << figure.Script(out).string() << "')\n";
  }
  for (const fs::path& svg : r.missing_diagrams) {
    const fs::path dot = fs::path(svg).replace_extension(".dot");
    std::cerr << "warning: could not draw " << svg.string() << " (dot -Tsvg '" << dot.string()
              << "' -o '" << svg.string() << "')\n";
  }
  const Runs runs(jobs, r.runs);
  const std::string tables = ResultTables(runs, jobs, s.sensors, s.seed, !s.tuned_gains.empty());
  ReportSettings report{s.plant, s.sensors, s.integrator, "", "", s.seed};
  std::ostringstream detail;
  if (options.simulator.scheme == IntegrationScheme::kRk45) {
    detail << "rtol " << options.simulator.rk45.rtol << ", atol " << options.simulator.rk45.atol;
  } else {
    detail << "step " << options.simulator.rk4_step_s << " s";
  }
  report.integrator_detail = detail.str();
  report.controller = s.params.empty() ? "`ControllerParams::Paper()` (CONTROL.md 4.10)"
                                       : "from `" + s.params + "`";
  if (!s.tuned_gains.empty()) {
    report.controller = "per variant tuned for the chain (`" + s.tuned_gains + "/" + s.sensors +
                        "_VARIANT.yaml` over " + report.controller +
                        ", which the comparison "
                        "runs keep)";
  }
  report.period_s = options.controller.period_s;
  report.preroll_s = options.preroll_s;
  report.runs = r.runs.size();
  report.threads = s.jobs;
  report.runs_s = r.runs_s;
  report.total_s = total_s;
  report.log_every = s.log_every;
  WriteFileAtomically(out / "report.md", ReportMarkdown(report, tables, drawn));
  std::cout << tables;
  std::printf(
      "%zu runs: %.1f s for the runs, their logs, figures and diagrams, %.1f s in all; wrote "
      "%s/report.md, summary.csv, %zu figures\n",
      r.runs.size(), r.runs_s, total_s, s.out.c_str(), drawn.size());
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  CommandLine app("Reproduces the paper's Tables 3 and 4 and Figures 3-7 on the simulated Scorbot");
  AddOptions(app, s);
  if (const auto exit_code = app.Parse(argc, argv)) return *exit_code;

  std::vector<Job> jobs;
  ExperimentOptions options;
  std::map<Variant, ExperimentOptions> tuned;
  std::vector<fs::path> dots;
  try {  // every argument is checked before anything is written
    if (s.jobs < 1)
      throw std::invalid_argument("--jobs " + std::to_string(s.jobs) + ": must be >= 1");
    if (s.log_every < 1)
      throw std::invalid_argument("--log-every " + std::to_string(s.log_every) + ": must be >= 1");
    options = OptionsInForce(s, app);
    if (s.print_params) {
      std::fputs(ExperimentParamsYaml(options).c_str(), stdout);
      return 0;
    }
    tuned = TunedOptions(s, options);
    jobs = SelectJobs(s.only, s.sensors, !tuned.empty());
    const fs::path out(s.out);
    try {
      for (const char* sub : {"logs", "figures", "diagrams"}) fs::create_directories(out / sub);
      for (const Job& job : jobs) fs::create_directories((out / "logs" / job.Name()).parent_path());
    } catch (const fs::filesystem_error& e) {
      throw std::runtime_error("cannot create output folder '" + s.out +
                               "': " + e.code().message());
    }
    dots = WriteDiagramSources(out, options.controller);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }

  const auto start = std::chrono::steady_clock::now();
  const std::vector<Figure> figures = PlanFigures(jobs, options.controller.friction);
  Results results;
  RunAll(s, options, tuned, jobs, figures, dots, results);
  for (const std::string& e : results.errors) {
    if (e.empty()) continue;
    std::cerr << "error: " << e << "\n";
    return 2;
  }
  try {
    const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    WriteOutputs(s, options, jobs, figures, results, total_s);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  // The tables' runs set the exit code: a comparison run that diverges is a finding.
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (jobs[k].main && results.runs[k].diverged) return 1;
  return 0;
}
