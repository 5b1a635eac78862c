#include "framework/analysis/monte_carlo.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "framework/analysis/job_pool.h"
#include "framework/random.h"

namespace blocksim {

std::uint64_t SampleSeed(std::uint64_t base_seed, std::int64_t index) {
  return Mix64(Mix64(base_seed) ^ Mix64(static_cast<std::uint64_t>(index)));
}

double Quantile(std::vector<double> values, double p) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1) * p;
  const auto below = static_cast<std::size_t>(std::floor(h));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (h - static_cast<double>(below)) * (values[above] - values[below]);
}

MonteCarloResult RunSample(const SampleFunction& run, std::int64_t index, std::uint64_t seed) {
  MonteCarloResult r;
  r.index = index;
  r.seed = seed;
  const auto start = std::chrono::steady_clock::now();
  try {
    r.output = run(index, seed);
  } catch (const std::exception& e) {
    r.output = {};
    r.error = e.what();
    if (r.error.empty()) r.error = "exception without a message";
  } catch (...) {
    r.output = {};
    r.error = "unknown exception";
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::vector<MonteCarloResult> RunMonteCarlo(std::int64_t num_samples, const SampleFunction& run,
                                            const MonteCarloOptions& options) {
  if (num_samples < 0)
    throw std::invalid_argument("RunMonteCarlo: num_samples = " + std::to_string(num_samples) +
                                ", must be >= 0");
  if (options.num_threads < 0)
    throw std::invalid_argument("RunMonteCarlo: num_threads = " +
                                std::to_string(options.num_threads) + ", must be >= 0");
  std::vector<std::int64_t> todo;
  for (std::int64_t i = 0; i < num_samples; ++i)
    if (!options.skip || !options.skip(i)) todo.push_back(i);
  std::vector<MonteCarloResult> results(todo.size());
  std::mutex report;           // on_result: one call at a time,
  bool report_failed = false;  // and none after one threw
  RunJobs(todo.size(), options.num_threads, [&](std::size_t k) {
    results[k] = RunSample(run, todo[k], SampleSeed(options.base_seed, todo[k]));
    if (!options.on_result) return;
    std::lock_guard<std::mutex> lock(report);
    if (report_failed) return;
    try {
      options.on_result(results[k]);
    } catch (...) {
      report_failed = true;
      throw;
    }
  });
  return results;
}

}  // namespace blocksim
