// RunMonteCarlo: the results do not depend on the number of threads or the order of completion,
// a sample replays alone from its seed, a throwing sample is a result, skipped samples are not
// run, and the seeds depend on the base seed and the index only.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>
#include <thread>

#include "framework/analysis/monte_carlo.h"
#include "framework/random.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

// A sample that depends on its seed only, and takes a time that varies with the index so that
// threads finish out of order.
SampleOutput Noisy(std::int64_t index, std::uint64_t seed) {
  if (index % 3 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));
  double sum = 0;
  for (int k = 0; k < 100; ++k) sum += GaussianAt(seed, k);
  return {{sum, UniformAt(seed, 1000)}, "sample " + std::to_string(index)};
}

TEST(MonteCarlo, ResultsAreTheSameOnAnyNumberOfThreads) {
  MonteCarloOptions one;
  one.base_seed = 42;
  one.num_threads = 1;
  const auto reference = RunMonteCarlo(40, Noisy, one);
  ASSERT_EQ(reference.size(), 40u);
  for (int threads : {2, 3, 8}) {
    MonteCarloOptions many = one;
    many.num_threads = threads;
    const auto results = RunMonteCarlo(40, Noisy, many);
    ASSERT_EQ(results.size(), reference.size());
    for (std::size_t k = 0; k < results.size(); ++k) {
      EXPECT_EQ(results[k].index, static_cast<std::int64_t>(k));
      EXPECT_EQ(results[k].seed, reference[k].seed);
      EXPECT_EQ(results[k].output.values, reference[k].output.values) << threads << " threads";
      EXPECT_EQ(results[k].output.note, reference[k].output.note);
    }
  }
}

TEST(MonteCarlo, ASampleReplaysAloneFromItsSeed) {
  MonteCarloOptions options;
  options.base_seed = 7;
  const auto results = RunMonteCarlo(20, Noisy, options);
  const MonteCarloResult again = RunSample(Noisy, 13, SampleSeed(7, 13));
  EXPECT_EQ(again.seed, results[13].seed);
  EXPECT_EQ(again.output.values, results[13].output.values);
}

TEST(MonteCarlo, SeedsDependOnTheBaseSeedAndTheIndexOnly) {
  std::set<std::uint64_t> seeds;
  for (std::int64_t i = 0; i < 1000; ++i) seeds.insert(SampleSeed(3, i));
  EXPECT_EQ(seeds.size(), 1000u);  // distinct per index
  EXPECT_NE(SampleSeed(3, 5), SampleSeed(4, 5));
  MonteCarloOptions a, b;
  a.base_seed = b.base_seed = 3;
  b.skip = [](std::int64_t i) { return i < 5; };  // running fewer does not move the others
  const auto all = RunMonteCarlo(10, Noisy, a), some = RunMonteCarlo(10, Noisy, b);
  ASSERT_EQ(some.size(), 5u);
  for (const auto& r : some) {
    EXPECT_GE(r.index, 5);
    EXPECT_EQ(r.seed, all[r.index].seed);
    EXPECT_EQ(r.output.values, all[r.index].output.values);
  }
}

TEST(MonteCarlo, AThrowingSampleIsAResultWithItsMessage) {
  const SampleFunction sometimes = [](std::int64_t i, std::uint64_t seed) {
    if (i == 4) throw std::runtime_error("plant 4 diverged");
    return Noisy(i, seed);
  };
  std::atomic<int> reported{0};
  MonteCarloOptions options;
  options.num_threads = 2;
  options.on_result = [&](const MonteCarloResult&) { ++reported; };
  const auto results = RunMonteCarlo(9, sometimes, options);
  EXPECT_EQ(reported, 9);
  EXPECT_EQ(results[4].error, "plant 4 diverged");
  EXPECT_TRUE(results[4].output.values.empty());
  for (std::size_t k = 0; k < results.size(); ++k) {
    if (k != 4) {
      EXPECT_TRUE(results[k].error.empty()) << k;
    }
    EXPECT_GE(results[k].wall_s, 0);
  }
}

TEST(MonteCarlo, OnResultIsCalledOneAtATime) {
  std::atomic<int> inside{0}, most{0}, calls{0};
  MonteCarloOptions options;
  options.num_threads = 4;
  options.on_result = [&](const MonteCarloResult&) {
    most = std::max(most.load(), ++inside);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    --inside;
    ++calls;
  };
  RunMonteCarlo(30, Noisy, options);
  EXPECT_EQ(calls, 30);
  EXPECT_EQ(most, 1);
}

TEST(MonteCarlo, AFailingOnResultStopsTheStudyAndIsRethrown) {
  MonteCarloOptions options;
  options.num_threads = 2;
  std::atomic<int> calls{0};
  options.on_result = [&](const MonteCarloResult&) {
    if (++calls == 3) throw std::runtime_error("disk full");
  };
  EXPECT_THAT([&] { RunMonteCarlo(1000, Noisy, options); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("disk full")));
  EXPECT_EQ(calls, 3);
}

TEST(MonteCarlo, BadArgumentsAreNamed) {
  EXPECT_THAT([] { RunMonteCarlo(-1, Noisy); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("num_samples = -1")));
  MonteCarloOptions options;
  options.num_threads = -2;
  EXPECT_THAT([&] { RunMonteCarlo(3, Noisy, options); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("num_threads = -2")));
  EXPECT_TRUE(RunMonteCarlo(0, Noisy).empty());
}

}  // namespace
}  // namespace blocksim

namespace blocksim {
namespace {

// Type 7: h = (n − 1) p, between the order statistics below and above h.
TEST(Quantile, InterpolatesBetweenOrderStatisticsByHand) {
  const std::vector<double> v = {7, 1, 5, 3};  // sorted: 1 3 5 7
  EXPECT_EQ(Quantile(v, 0), 1);
  EXPECT_EQ(Quantile(v, 1), 7);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 4);     // h = 1.5
  EXPECT_DOUBLE_EQ(Quantile(v, 0.95), 6.7);  // h = 2.85: 5 + 0.85·2
  EXPECT_EQ(Quantile({2.5}, 0.3), 2.5);
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
}

}  // namespace
}  // namespace blocksim
