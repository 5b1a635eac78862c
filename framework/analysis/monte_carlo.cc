#include "framework/analysis/monte_carlo.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "framework/random.h"

namespace blocksim {

std::uint64_t SampleSeed(std::uint64_t base_seed, std::int64_t index) {
  return Mix64(Mix64(base_seed) ^ Mix64(static_cast<std::uint64_t>(index)));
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
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::max(
      1, std::min<int>(options.num_threads > 0 ? options.num_threads : cores,
                       static_cast<int>(std::min<std::size_t>(todo.size(), 1 << 20))));

  std::vector<MonteCarloResult> results(todo.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex report;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t k = next++; k < todo.size() && !stop; k = next++) {
      results[k] = RunSample(run, todo[k], SampleSeed(options.base_seed, todo[k]));
      if (!options.on_result) continue;
      std::lock_guard<std::mutex> lock(report);
      if (stop) break;
      try {
        options.on_result(results[k]);
      } catch (...) {
        failure = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace blocksim
