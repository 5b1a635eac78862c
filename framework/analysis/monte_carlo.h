#pragma once
// Monte Carlo studies: run one function on many samples, each with a seed derived from the
// study's base seed and the sample's index alone, on threads, and collect one result per sample.
// Because a sample's seed does not depend on who runs it or when, the results are the same for
// any number of threads (or MPI ranks, which examples/robustness_study spreads the samples over)
// and any order of completion, and a single sample is replayed by calling the function with its
// index and SampleSeed(base_seed, index). A sample that throws is a result carrying the
// message, not the end of the study. Nothing here knows what a sample simulates.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace blocksim {

/// The seed of sample `index` of a study with `base_seed`.
std::uint64_t SampleSeed(std::uint64_t base_seed, std::int64_t index);

/// What one sample produces: numbers, and a note (for example why a run diverged).
struct SampleOutput {
  std::vector<double> values;
  std::string note;
};

struct MonteCarloResult {
  std::int64_t index = 0;
  std::uint64_t seed = 0;
  SampleOutput output;  // empty if the sample threw
  double wall_s = 0;
  std::string error;    // the exception's message if the sample threw, else empty
};

/// Runs one sample: from its index and seed to its output. Called from several threads at once,
/// so it must not share mutable state between calls.
using SampleFunction = std::function<SampleOutput(std::int64_t index, std::uint64_t seed)>;

struct MonteCarloOptions {
  std::uint64_t base_seed = 0;
  int num_threads = 0;  // 0: one per core
  /// Samples for which this returns true are not run (e.g. finished in an earlier run).
  std::function<bool(std::int64_t index)> skip;
  /// Called once per finished sample, on the thread that ran it, one call at a time (in order
  /// of completion): progress, or storing results as they come.
  std::function<void(const MonteCarloResult&)> on_result;
};

/// Runs samples 0 … num_samples − 1 (less those skipped) and returns their results by index.
/// Throws std::invalid_argument for num_samples < 0 or num_threads < 0; an exception from
/// on_result stops the study and is rethrown once the running samples have finished.
std::vector<MonteCarloResult> RunMonteCarlo(std::int64_t num_samples, const SampleFunction& run,
                                            const MonteCarloOptions& options = {});

/// The p-quantile (0 ≤ p ≤ 1) of `values`, linear between order statistics (the "type 7"
/// quantile of R and numpy's default); NaN if empty.
double Quantile(std::vector<double> values, double p);

/// Runs one sample as RunMonteCarlo does (seed, timing, an exception caught into `error`).
MonteCarloResult RunSample(const SampleFunction& run, std::int64_t index, std::uint64_t seed);

}  // namespace blocksim
