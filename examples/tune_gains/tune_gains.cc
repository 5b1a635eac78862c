// Tunes the controller's gains for each variant of a tuning file (e.g. studies/tune_realistic.yaml)
// on its evaluation set, every evaluation stored in SQLite as it finishes: run it again on the
// same database to resume (what is stored is read back, not run). Then, per variant, writes the
// best candidate as a parameter file (OUT/SENSORS_VARIANT.yaml, for reproduce_paper --params or
// --tuned-gains), its evaluations (CSV), the convergence figure and a table of its runs, and
// with --validate N runs it on N fresh plants and chain seeds of the validation scenarios. Under
// `mpirun -n K` each candidate's runs are spread over the ranks, to the same numbers:
//   build/examples/tune_gains studies/tune_realistic.yaml --out out/tune --validate 459
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "diagrams/tuning_database.h"
#include "examples/common/command_line.h"
#include "examples/common/external_tools.h"
#include "examples/common/interrupt.h"
#include "examples/common/ranks.h"
#include "examples/common/text_output.h"
#include "examples/tune_gains/tuning_ranks.h"
#include "framework/analysis/failure_bound.h"
#include "framework/memory.h"

namespace fs = std::filesystem;
using namespace blocksim;

namespace {

struct Settings {
  std::string tuning_file, db, out = "out/tune_gains";
  int jobs = 0;  // threads per process; 0: every core, under mpirun 1
  std::int64_t validate = 0;
};

// "[AF_DSC  37/100 local ] 1.234e-04 | best 1.101e-04 (#21) | 0.9 evaluations/s", at most every
// 2 s and for every new best; evaluations read back from the database are counted, not printed.
class TuningLog {
 public:
  TuningLog(Variant variant, int budget) : variant_(VariantName(variant)), budget_(budget) {}

  void operator()(const TuningProgress& p) {
    const TuneRecord& rec = p.evaluation.record;
    if (p.result.best == rec.index) best_ = p.evaluation;
    if (p.replayed) {
      ++replayed_;
      return;
    }
    CountStored();
    ++run_;
    const auto now = std::chrono::steady_clock::now();
    const bool new_best = p.result.best == rec.index;
    if (!new_best && now - last_ < std::chrono::seconds(2)) return;
    last_ = now;
    const double rate = run_ / std::chrono::duration<double>(now - start_).count();
    std::string best = "none feasible yet";
    if (p.result.Found())
      best =
          Sci(p.result.Best().evaluation.objective) + " (#" + std::to_string(p.result.best) + ")";
    std::fprintf(stderr, "[%-10s %4d/%d %-6s] %-10s %s| best %s | %.2f evaluations/s%s\n",
                 variant_.c_str(), rec.index + 1, budget_, rec.stage ? "local" : "global",
                 rec.evaluation.Feasible() ? Sci(rec.evaluation.objective).c_str() : "infeasible",
                 rec.evaluation.Feasible() ? "" : ("(" + rec.evaluation.note + ") ").c_str(),
                 best.c_str(), rate,
                 replayed_ ? (", " + std::to_string(replayed_) + " read back").c_str() : "");
  }

  /// The best candidate so far: its runs and loops.
  const StoredEvaluation& best() const { return best_; }

 private:
  std::string variant_;
  int budget_;
  int run_ = 0, replayed_ = 0;
  StoredEvaluation best_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

std::string LoopsTable(const std::vector<TuningLoop>& loops) {
  std::ostringstream md;
  md << "| scenario | spectral radius | delay margin (ms) | disk margin |\n|---|---|---|---|\n";
  for (const TuningLoop& l : loops) {
    md << "| " << l.scenario << " | ";
    if (!l.error.empty()) {
      md << "no analysis: " << l.error << " | | |\n";
      continue;
    }
    char row[96];
    std::snprintf(row, sizeof row, "%.6f | %.2f | %.3f |\n", l.loop_radius, 1e3 * l.delay_margin_s,
                  l.disk_margin);
    md << row;
  }
  return md.str();
}

std::string RunsTable(const std::vector<TuningRun>& runs, int joints) {
  std::ostringstream md;
  md << "| scenario | sample | seed |";
  for (int j = 1; j <= joints; ++j) md << " RMS q" << j << " (rad) |";
  md << " max abs e (rad) | diverged |\n|---|---|---|";
  for (int j = 0; j < joints; ++j) md << "---|";
  md << "---|---|\n";
  for (const TuningRun& r : runs) {
    md << "| " << r.scenario << " | " << r.sample_index << " | " << r.seed << " |";
    for (int j = 0; j < joints; ++j) md << " " << Sci(r.rms_rad[j]) << " |";
    md << " " << Sci(r.max_abs_error_rad) << " | "
       << (r.diverged ? "at t = " + OneDecimal(r.stop_time_s) + " s: " + r.reason : "no") << " |\n";
  }
  return md.str();
}

void WriteRunsCsv(const fs::path& path, const std::vector<TuningRun>& runs, int joints) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "scenario,sample_index,seed";
  for (int j = 1; j <= joints; ++j) csv << ",rms_q" << j << "_rad";
  csv << ",max_abs_error_rad,diverged,stop_time_s,reason\n";
  for (const TuningRun& r : runs) {
    csv << r.scenario << ',' << r.sample_index << ',' << r.seed;
    for (int j = 0; j < joints; ++j) csv << ',' << r.rms_rad[j];
    csv << ',' << r.max_abs_error_rad << ',' << r.diverged << ',' << r.stop_time_s << ','
        << CsvField(r.reason) << '\n';
  }
  WriteFileAtomically(path, csv.str());
}

// evaluations.csv and the convergence figure: each candidate's objective (infeasible ones on
// the top edge) and the best so far.
bool WriteConvergence(const fs::path& out, const TuningFile& tuning, Variant variant,
                      const TuneResult& result) {
  const std::string name = VariantName(variant);
  const fs::path csv = out / (name + "_evaluations.csv"), script = out / (name + "_convergence.gp"),
                 png = out / (name + "_convergence.png");
  std::ostringstream data;
  data.precision(17);
  data << "evaluation,stage";
  for (const TuningParameter& p : tuning.parameters) data << ',' << CsvField(p.name);
  data << ",objective,constraint,feasible,best_so_far,note\n";
  double best = NAN;
  for (const TuneRecord& r : result.records) {
    const TuneEvaluation& e = r.evaluation;
    if (e.Feasible() && !(e.objective >= best)) best = e.objective;
    data << r.index << ',' << (r.stage ? "local" : "global");
    for (double v : r.values) data << ',' << v;
    data << ',' << e.objective << ',' << e.constraint << ',' << e.Feasible() << ',' << best << ','
         << CsvField(e.note) << '\n';
  }
  WriteFileAtomically(csv, data.str());
  const int p = static_cast<int>(tuning.parameters.size());
  const int objective = 3 + p, feasible = 5 + p, best_column = 6 + p;
  std::ostringstream gp;
  gp << "set terminal pngcairo size 800,450\nset output '" << png.string()
     << "'\nset datafile separator comma\nset datafile missing 'nan'\nset termoption noenhanced\n"
     << "set logscale y\nset format y '%.0e'\nset grid\nset key top right\n"
     << "set xlabel 'evaluation'\nset ylabel '" << NameOf(TuneMetricNames(), tuning.metric) << " "
     << tuning.statistic.Name() << " [rad]'\nset title '" << name << ": " << tuning.study.sensors
     << " chain, " << result.records.size() << " evaluations'\n"
     << "plot '" << csv.string() << "' skip 1 using 1:($" << feasible << " == 1 ? $" << objective
     << " : 1/0) with points pointtype 7 pointsize 0.6 title 'feasible', '' skip 1 using 1:"
     << best_column << " with steps linewidth 2 title 'best so far'\n";
  WriteFileAtomically(script, gp.str());
  return DrawFigure(script, png);
}

std::string ParameterList(const TuningFile& tuning, const std::vector<double>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i)
    text += (i ? ", " : "") + tuning.parameters[i].name + " = " + FormatNumber(values[i]);
  return text;
}

// A validation's runs are held in memory until its report: at most a quarter of the machine's
// (--validate 1000000000000 was accepted and grew past 11 GB).
void CheckValidationSize(const TuningFile& tuning, std::int64_t samples) {
  const double runs = static_cast<double>(samples) * tuning.validate_scenarios.size();
  constexpr double kBytesPerRun = sizeof(TuningRun) + 128;  // its RMS vector, strings, the copy
  if (runs * kBytesPerRun <= MemoryBudgetBytes()) return;
  throw std::invalid_argument(
      "--validate " + std::to_string(samples) + ": " + FormatNumber(runs) +
      " runs are more than this machine can hold (at most " +
      std::to_string(static_cast<std::int64_t>(MemoryBudgetBytes() / kBytesPerRun)) +
      " in a quarter of its memory)");
}

// --validate: failures per scenario, and the bound on the failure probability they earn.
std::string ValidationReport(const TuningFile& tuning, const std::vector<TuningRun>& runs,
                             std::int64_t samples) {
  constexpr double kConfidence = 0.99;
  std::ostringstream md;
  md << "| scenario | runs | diverged | failure probability | worst RMS (rad) "
        "|\n|---|---|---|---|---|\n";
  for (const std::string& scenario : tuning.validate_scenarios) {
    std::int64_t failures = 0;
    double worst = 0;
    for (const TuningRun& r : runs) {
      if (r.scenario != scenario) continue;
      if (r.diverged) {
        ++failures;
      } else {
        worst = std::max(worst, r.rms_rad.maxCoeff());
      }
    }
    const double bound = FailureBound(samples, failures, kConfidence);
    md << "| " << scenario << " | " << samples << " | " << failures << " | "
       << OneDecimal(100.0 * static_cast<double>(failures) / static_cast<double>(samples))
       << " % observed, < " << OneDecimal(100 * bound) << " % with "
       << FormatNumber(100 * kConfidence) << " % confidence | " << Sci(worst) << " |\n";
  }
  md << "\nThe bound is the one-sided Clopper-Pearson bound: were the failure probability of a "
        "plant and chain drawn as these above it, k or fewer failures of N would happen less "
        "than 1 % of the time (with none, (1 - e)^N = 0.01).\n";
  return md.str();
}

struct VariantOutcome {
  Variant variant;
  bool found = false;
  std::string text;  // its section of summary.md
};

VariantOutcome TuneOne(const Settings& s, const TuningFile& tuning, Variant variant,
                       const CandidateRunner& runner, TuningDatabase& db) {
  const fs::path out(s.out);
  const std::string name = VariantName(variant);
  const int budget = tuning.options.global.evaluations + tuning.options.local.evaluations;
  const std::int64_t runs_per_candidate =
      static_cast<std::int64_t>(tuning.study.scenarios.size()) * tuning.study.samples_per_cell;
  std::fprintf(stderr, "tuning %s: %zu parameters, %d + %d evaluations of %lld runs each\n",
               name.c_str(), tuning.parameters.size(), tuning.options.global.evaluations,
               tuning.options.local.evaluations, static_cast<long long>(runs_per_candidate));
  TuningLog log(variant, budget);
  const TuneResult result =
      TuneVariant(tuning, variant, runner, &db, std::ref(log));  // it keeps the best runs
  const bool drawn = WriteConvergence(out, tuning, variant, result);
  VariantOutcome outcome{variant, result.Found(), ""};
  std::ostringstream md;
  md << "## " << name << "\n\n" << result.records.size() << " evaluations";
  if (!result.Found()) {
    const auto nearest = std::min_element(
        result.records.begin(), result.records.end(), [](const TuneRecord& a, const TuneRecord& b) {
          return a.evaluation.constraint < b.evaluation.constraint;
        });
    md << ", none feasible: every candidate had a run diverge"
       << (tuning.loop.Any() ? " or a loop outside its bounds" : "") << ". Nearest (#"
       << nearest->index << ", " << ParameterList(tuning, nearest->values)
       << "): " << nearest->evaluation.note << "\n\n";
    outcome.text = md.str();
    std::cout << outcome.text;
    return outcome;
  }
  const TuneRecord& best = result.Best();
  md << "; best #" << best.index << " (" << (best.stage ? "local" : "global")
     << " stage): " << NameOf(TuneMetricNames(), tuning.metric) << " " << tuning.statistic.Name()
     << " = " << Sci(best.evaluation.objective) << " rad\n\n"
     << ParameterList(tuning, best.values) << "\n\n";
  std::ostringstream header;
  header << "Gains of " << name << " for the " << tuning.study.sensors << " chain, tuned by\n"
         << "  tune_gains " << tuning.study.source << "\n"
         << "best of " << result.records.size() << " evaluations (#" << best.index
         << "): " << NameOf(TuneMetricNames(), tuning.metric) << " " << tuning.statistic.Name()
         << " " << Sci(best.evaluation.objective) << " rad over " << runs_per_candidate << " runs.";
  const fs::path gains = out / tuning.GainsFileName(variant);
  WriteFileAtomically(gains, GainsYaml(tuning, best.values, header.str()));
  const std::vector<TuningRun>& best_runs = log.best().runs;
  WriteRunsCsv(out / (name + "_best_runs.csv"), best_runs, tuning.study.num_joints());
  md << "Its runs (the evaluation set):\n\n"
     << RunsTable(best_runs, tuning.study.num_joints()) << "\n";
  if (tuning.loop.Any()) {
    md << "Its loop on the nominal plant at t = " << FormatNumber(tuning.loop.at_s) << " s:\n\n"
       << LoopsTable(log.best().loops) << "\n";
  }
  if (s.validate > 0) {
    const std::vector<TuningRun> validation =
        ValidateCandidate(tuning, variant, best.values, s.validate, runner, &db);
    WriteRunsCsv(out / (name + "_validation.csv"), validation, tuning.study.num_joints());
    md << "Validation on " << s.validate << " fresh plants and chain seeds:\n\n"
       << ValidationReport(tuning, validation, s.validate) << "\n";
  }
  md << "Wrote " << gains.string() << (drawn ? ", " + name + "_convergence.png" : "") << ".\n\n";
  outcome.text = md.str();
  std::cout << outcome.text;
  return outcome;
}

int Main(int argc, char** argv, const Ranks& ranks) {
  Settings s;
  CommandLine app(
      "Tunes the controller's gains of each variant of a tuning file on its evaluation set");
  app.Add("tuning", s.tuning_file, "the tuning file (YAML), e.g. studies/tune_realistic.yaml")
      .Required();
  app.Add("--db", s.db, "the SQLite database (default: the file's database:)");
  app.Add("--jobs", s.jobs, "threads per process (default: every core; under mpirun: 1)");
  app.Add("--out", s.out, "output folder").ShowDefault();
  app.Add("--validate", s.validate,
          "run each best candidate on N fresh plants and chain seeds of the validation "
          "scenarios (459 bounds a failure rate of 1 % with 99 % confidence)");
  if (const auto exit_code = app.Parse(argc, argv)) return *exit_code;  // on all ranks

  // Every rank reads the tuning file, rank 0 alone opens the database and writes; any rank's
  // failure stops all of them together.
  TuningFile tuning;
  std::unique_ptr<TuningDatabase> db;
  int status = 0;
  try {  // every argument is checked before anything runs
    if (s.jobs < 0)
      throw std::invalid_argument("--jobs " + std::to_string(s.jobs) + ": must be >= 0");
    if (s.validate < 0)
      throw std::invalid_argument("--validate " + std::to_string(s.validate) + ": must be >= 0");
    tuning = LoadTuningFile(s.tuning_file);
    CheckValidationSize(tuning, s.validate);
    if (s.db.empty()) s.db = tuning.study.database;
    if (ranks.owner()) {
      std::error_code ec;
      if (const fs::path parent = fs::path(s.db).parent_path(); !parent.empty())
        fs::create_directories(parent, ec);  // out/ on a fresh checkout; a failure: the open's
      db = std::make_unique<TuningDatabase>(s.db, tuning);
      fs::create_directories(s.out, ec);
      if (ec)
        throw std::runtime_error("cannot create output folder '" + s.out + "': " + ec.message());
    }
  } catch (const std::exception& e) {
    std::cerr << ranks.ErrorPrefix() << "error: " << e.what() << "\n";
    status = 2;
  }
  if ((status = ShareStatus(ranks, status)) != 0) return status;
  const int threads = s.jobs > 0 ? s.jobs
                      : ranks.mpi
                          ? 1
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!ranks.owner()) {
    ServeTuning(tuning);
    return 0;
  }
  ExitOnInterrupt("tune_gains", "evaluations", s.db);
  const CandidateRunner runner =
      ranks.mpi ? RanksRunner(tuning, threads) : ThreadsRunner(tuning, threads);
  if (ranks.mpi)
    std::fprintf(stderr, "%d ranks, %d threads on rank 0 and 1 on each other\n", ranks.size,
                 threads);

  std::ostringstream summary;
  summary << "# Tuning " << s.tuning_file << "\n\nDatabase " << s.db << "; " << tuning.study.sensors
          << " chain; each candidate on " << tuning.study.scenarios.size() << " scenarios x "
          << tuning.study.samples_per_cell << " perturbed plants.\n\n";
  bool all_found = true;
  try {
    for (Variant v : tuning.study.variants) {
      const VariantOutcome outcome = TuneOne(s, tuning, v, runner, *db);
      summary << outcome.text;
      all_found = all_found && outcome.found;
      WriteFileAtomically(fs::path(s.out) / "summary.md", summary.str());  // what is done so far
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return AbortRanks(ranks, 2);  // the other ranks may be amid a candidate's runs
  }
  if (ranks.mpi) ReleaseRanks();
  std::printf("wrote %s/summary.md\n", s.out.c_str());
  return all_found ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return RunOnRanks(argc, argv, Main); }
