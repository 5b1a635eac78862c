#pragma once
// Gain tuning of the paper's experiment (a YAML file, e.g. studies/tune_realistic.yaml): a
// study's settings (study.h) say what a candidate is run on — the evaluation set: each variant
// tuned apart, on every scenario × samples_per_cell perturbed plants, each plant with its own
// measurement-chain seed, the same plants and seeds for every candidate (common random
// numbers) — and these keys what is tuned and how:
//
//   parameters:                    # ExperimentOptions' number fields, by path
//     - {name: controller.tau2, lower: 0.002, upper: 0.05, log: true}
//     - {name: "controller.laws.rho3.gain[0]", lower: 1, upper: 2e4, log: true}
//     - {name: controller.c1, lower: 0.5, upper: 2, log: true, relative: true}  # × its value
//   objective: {metric: rms, statistic: mean}   # or log_rms, max_error; max, p90
//   global: {algorithm: direct_l, evaluations: 60}
//   local: {algorithm: cobyla, evaluations: 40}
//   validate: {scenarios: [sine, circle, circle_dist, sine_nograv]}
//   loop: {min_disk_margin: 0.2, min_delay_margin: 0.003, max_spectral_radius: 0.9999,
//          scenarios: [sine], at: 0}   # bounds on the loop analysis of the nominal plant
//
// A candidate whose run diverges is infeasible (Tune's constraint: how early the first run
// stopped, or how near its largest error came to the divergence threshold), whatever its RMS;
// so is one outside the `loop` bounds.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "diagrams/study.h"
#include "framework/analysis/tune.h"

namespace blocksim {

/// A run's number: rms — the mean over the joints of their RMS error; log_rms — the mean of
/// log10 of it; max_error — the largest |e| of any joint.
enum class TuneMetric { kRms, kLogRms, kMaxError };
const NameTable<TuneMetric>& TuneMetricNames();

/// Over the evaluation set's runs: their mean, their largest, or a percentile (linear between
/// order statistics).
struct TuneStatistic {
  enum class Kind { kMean, kMax, kPercentile } kind = Kind::kMean;
  double percentile = 0;  // in (0, 100), for kPercentile
  /// "mean", "max", "p90".
  std::string Name() const;
  /// Throws std::invalid_argument for anything but those names.
  static TuneStatistic Parse(const std::string& name);
  double Of(std::vector<double> values) const;
};

/// A tuned field: Tune's parameter, named by the field's path, whose value replaces the field's
/// (every entry of a per-joint field, or the one "[j]" names) or, `relative`, multiplies its
/// value in the study's controller (each entry its own: c1 [120, 80] × 0.5 is [60, 40]; a gain
/// of either sign keeps its sign).
struct TuningParameter : TuneParameter {
  bool relative = false;
};

/// Bounds on a candidate's loop analysis (diagrams/loop_analysis.h: the nominal plant, each
/// scenario's loop linearized at `at_s` on the run): outside any of them it is infeasible. NaN:
/// no bound.
struct LoopBounds {
  double at_s = 0;                     // default: the start state
  std::vector<std::string> scenarios;  // default: the tuning's
  /// The largest |multiplier| of the closed loop's modes that are not neutral (loop_radius).
  double max_spectral_radius = std::numeric_limits<double>::quiet_NaN();
  /// The least delay margin over the joints, each loop broken at its held voltage (s).
  double min_delay_margin_s = std::numeric_limits<double>::quiet_NaN();
  /// The MIMO disk margin α (all joints at once).
  double min_disk_margin = std::numeric_limits<double>::quiet_NaN();

  bool Any() const;
};

struct TuningFile {
  Study study;  // the evaluation set and the plant, controller and chain around the candidates
  std::vector<TuningParameter> parameters;
  TuneOptions options;
  TuneMetric metric = TuneMetric::kRms;
  TuneStatistic statistic;
  std::vector<std::string> validate_scenarios;  // --validate's; default: every scenario
  LoopBounds loop;

  /// What makes two tunings the same (their stored evaluations reusable): the study's identity
  /// and its samples per cell, the parameters, the stages, the objective and the loop bounds.
  std::vector<std::pair<std::string, std::string>> Identity() const;
  /// The file of gains a tuning of `variant` writes and reproduce_paper --tuned-gains reads:
  /// "SENSORS_VARIANT.yaml" (gains are for a chain).
  std::string GainsFileName(Variant variant) const;
  /// The parameters as Tune searches them.
  std::vector<TuneParameter> SearchSpace() const;
};

/// "SENSORS_VARIANT.yaml": the gains file of a variant tuned for a chain.
std::string TunedGainsFileName(const std::string& sensors, Variant variant);

/// Reads a tuning file. Unknown keys, wrong types, an unknown parameter, bounds reversed or
/// outside the field's limits, a log scale over a non-positive range, a parameter listed twice,
/// an empty evaluation set: std::invalid_argument "FILE:LINE: key 'KEY': what is wrong".
TuningFile LoadTuningFile(const std::string& path);
TuningFile ParseTuningFile(const std::string& text, const std::string& source);

/// One run of a candidate.
struct TuningRun {
  std::string scenario;
  std::int64_t sample_index = 0;
  std::uint64_t seed = 0;  // the plant's and (drawn from it) the chain's
  Vector rms_rad;          // per joint
  double max_abs_error_rad = 0;
  bool diverged = false;
  double stop_time_s = 0;
  std::string reason;  // why it diverged, or the error it threw
  double wall_s = 0;
};

/// The experiment options of `values` (in the parameters' order) on sample `seed`.
ExperimentOptions CandidateOptions(const TuningFile& tuning, const std::vector<double>& values,
                                   std::uint64_t seed, SampledPlant* sampled);

/// A candidate's runs: `variant` with `values` on `scenarios` × samples 0 … samples − 1 of
/// `base_seed` (sample i's plant and chain from SampleSeed(base_seed, i) in every scenario).
struct CandidateRuns {
  Variant variant = Variant::kAfDsmc;
  std::vector<double> values;
  std::vector<std::string> scenarios;
  std::int64_t samples = 0;
  std::uint64_t base_seed = 0;

  /// The runs to make, scenario-major: scenario, sample index and seed, no results yet.
  std::vector<TuningRun> Pending() const;
};

/// The evaluation set of `values`: the study's scenarios × samples of its seed.
CandidateRuns EvaluationSet(const TuningFile& tuning, Variant variant,
                            const std::vector<double>& values);

/// Makes `run` (one of candidate.Pending()): its results and wall time. A run whose values the
/// blocks refuse counts as diverged at its start, the message its reason; nothing is thrown.
void MakeRun(const TuningFile& tuning, const CandidateRuns& candidate, TuningRun& run);

/// Who makes a candidate's runs — threads of this process (ThreadsRunner) or MPI ranks
/// (tune_gains under mpirun) — each by MakeRun, so the numbers do not depend on who: those of
/// candidate.Pending() that `skip` does not name, returned in order, `on_run` called as each
/// finishes (one call at a time).
using CandidateRunner = std::function<std::vector<TuningRun>(
    const CandidateRuns& candidate, const std::function<bool(const TuningRun&)>& skip,
    const std::function<void(const TuningRun&)>& on_run)>;

/// On `threads` threads (RunMonteCarlo; 0: every core).
CandidateRunner ThreadsRunner(const TuningFile& tuning, int threads);

/// The evaluation set's runs of `values` on `threads` threads.
std::vector<TuningRun> RunEvaluationSet(const TuningFile& tuning, Variant variant,
                                        const std::vector<double>& values, int threads);

/// A candidate's loop analysis on one scenario: what the bounds are checked on.
struct TuningLoop {
  std::string scenario;
  double loop_radius = 0;     // Stability::loop_radius
  double delay_margin_s = 0;  // the least over the joints; 0 if the closed loop is unstable
  double disk_margin = 0;     // the MIMO α; 0 if the closed loop is unstable
  std::string error;          // why there is no analysis (the run stopped before `at`, …)
  double wall_s = 0;
};

/// The loop analyses the tuning's bounds ask for (none without bounds), on the nominal plant
/// with the candidate's values, one per loop scenario. Nothing is thrown: a failure is `error`.
std::vector<TuningLoop> AnalyzeCandidateLoops(const TuningFile& tuning, Variant variant,
                                              const std::vector<double>& values);

/// The base seed of --validate's fresh plants and chains (never the evaluation set's).
std::uint64_t ValidationSeed(const TuningFile& tuning);

/// The candidate's objective (the statistic of the metric over the runs) and its constraint, the
/// largest of: for a diverged run the fraction of the run it did not reach, (T − t_stop)/(T +
/// pre-roll) > 0; for a completed one its largest error over the divergence threshold, minus
/// one (< 0); for each loop and bound its shortfall relative to the bound (radius/max − 1,
/// 1 − margin/min; 1 for an analysis that failed).
TuneEvaluation Score(const TuningFile& tuning, const std::vector<TuningRun>& runs,
                     const std::vector<TuningLoop>& loops = {});

/// `values` as a parameter file (ExperimentOptions' YAML, only the fields tuned, each whole),
/// for reproduce_paper --params or --tuned-gains; `header` comes first as comments.
std::string GainsYaml(const TuningFile& tuning, const std::vector<double>& values,
                      const std::string& header);

}  // namespace blocksim
