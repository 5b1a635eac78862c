// RandomSource: reproducible and thread-safe randomness. The same seed gives a bitwise-identical
// run on any thread; two contexts never share a stream; two random blocks of one diagram are
// independent; and the statistics of 100,000 samples are those asked for.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "blocks/primitives/log_sink.h"
#include "blocks/primitives/random_source.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

constexpr double kPeriod = 1e-3;

// Two random sources (one 2-element Gaussian, one uniform) logged every sample.
std::unique_ptr<Diagram> TwoSources() {
  DiagramBuilder b("noise");
  RandomParams gaussian;
  gaussian.mean = 1.5;
  gaussian.stddev = 0.2;
  RandomParams uniform;
  uniform.distribution = RandomParams::Distribution::kUniform;
  uniform.lower = -1;
  uniform.upper = 3;
  auto& g = b.AddSystem<RandomSource>(gaussian, kPeriod, 2, 0.0, "gaussian");
  auto& u = b.AddSystem<RandomSource>(uniform, kPeriod, 1, 0.0, "uniform");
  auto& log_g = b.AddSystem<LogSink>(std::vector<std::string>{"g0", "g1"}, kPeriod, "log_g");
  auto& log_u = b.AddSystem<LogSink>(std::vector<std::string>{"u"}, kPeriod, "log_u");
  b.Connect(g.get_output_port("y"), log_g.get_input_port("u"));
  b.Connect(u.get_output_port("y"), log_u.get_input_port("u"));
  return b.Build();
}

struct Samples {
  std::vector<double> g0, g1, u;
};

Samples RunNoise(const Diagram& d, std::uint64_t seed, double duration_s) {
  auto ctx = d.CreateDefaultContext();
  ctx->SetRandomSeed(seed);
  Simulator sim(d, std::move(ctx));
  sim.AdvanceTo(duration_s);
  Context& c = sim.get_mutable_context();
  const Log& g = static_cast<const LogSink&>(d.GetSubsystemByName("log_g")).GetLog(c);
  const Log& u = static_cast<const LogSink&>(d.GetSubsystemByName("log_u")).GetLog(c);
  Samples s;
  for (std::size_t k = 0; k < g.num_samples(); ++k) {
    s.g0.push_back(g.value(k, 0));
    s.g1.push_back(g.value(k, 1));
    s.u.push_back(u.value(k, 0));
  }
  return s;
}

double Mean(const std::vector<double>& x) {
  double sum = 0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}
double Variance(const std::vector<double>& x) {
  const double m = Mean(x);
  double sum = 0;
  for (double v : x) sum += (v - m) * (v - m);
  return sum / static_cast<double>(x.size() - 1);
}
double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = Mean(a), mb = Mean(b);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sab += (a[k] - ma) * (b[k] - mb);
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}
double Lag1(const std::vector<double>& x) {
  return Correlation(std::vector<double>(x.begin(), x.end() - 1),
                     std::vector<double>(x.begin() + 1, x.end()));
}

// 100,000 samples: the standard error of a mean is σ/316, of a variance σ²·0.0045, of a
// correlation 0.0032. The bounds are about five standard errors.
TEST(RandomSource, StatisticsOfOneHundredThousandSamples) {
  const auto d = TwoSources();
  const Samples s = RunNoise(*d, 42, 100000 * kPeriod);
  ASSERT_EQ(s.g0.size(), 100000u);
  EXPECT_NEAR(Mean(s.g0), 1.5, 5 * 0.2 / 316);
  EXPECT_NEAR(Variance(s.g0), 0.04, 5 * 0.04 * 0.0045);
  EXPECT_NEAR(Mean(s.u), 1.0, 5 * (4 / std::sqrt(12.0)) / 316);
  EXPECT_NEAR(Variance(s.u), 16.0 / 12.0, 0.02 * 16.0 / 12.0);  // a uniform's variance: SE 0.3 %
  EXPECT_LT(std::abs(Lag1(s.g0)), 0.016);
  EXPECT_LT(std::abs(Lag1(s.u)), 0.016);
  // Independent streams: the two elements of one source, and the two sources.
  EXPECT_LT(std::abs(Correlation(s.g0, s.g1)), 0.016);
  EXPECT_LT(std::abs(Correlation(s.g0, s.u)), 0.016);
  for (double v : s.u) ASSERT_TRUE(v >= -1 && v < 3) << v;
}

TEST(RandomSource, SameSeedIsBitwiseIdenticalOnAnyThreadAndAnotherSeedIsNot) {
  const auto d = TwoSources();
  const Samples here = RunNoise(*d, 7, 0.5);
  Samples there[2];
  std::thread a([&] { there[0] = RunNoise(*d, 7, 0.5); });
  std::thread b([&] { there[1] = RunNoise(*d, 8, 0.5); });
  a.join();
  b.join();
  EXPECT_EQ(here.g0, there[0].g0);
  EXPECT_EQ(here.u, there[0].u);
  EXPECT_NE(here.g0, there[1].g0);
  EXPECT_NE(here.u, there[1].u);
}

// Two contexts of one diagram advanced in turns give what each gives alone: no shared generator.
TEST(RandomSource, ContextsNeverShareAStream) {
  const auto d = TwoSources();
  auto c1 = d->CreateDefaultContext(), c2 = d->CreateDefaultContext();
  c1->SetRandomSeed(3);
  c2->SetRandomSeed(3);
  Simulator s1(*d, std::move(c1)), s2(*d, std::move(c2));
  for (int k = 1; k <= 50; ++k) {
    s1.AdvanceTo(k * 0.01);
    if (k % 2 == 0) s2.AdvanceTo(k * 0.01);
  }
  s2.AdvanceTo(0.5);
  const auto& log1 =
      static_cast<const LogSink&>(d->GetSubsystemByName("log_g")).GetLog(s1.get_mutable_context());
  const auto& log2 =
      static_cast<const LogSink&>(d->GetSubsystemByName("log_g")).GetLog(s2.get_mutable_context());
  EXPECT_EQ(log1.values, log2.values);
  EXPECT_EQ(log1.values, [&] {
    const Samples alone = RunNoise(*d, 3, 0.5);
    std::vector<double> v;
    for (std::size_t k = 0; k < alone.g0.size(); ++k) {
      v.push_back(alone.g0[k]);
      v.push_back(alone.g1[k]);
    }
    return v;
  }());
}

TEST(RandomSource, HoldsEachSampleOverItsPeriod) {
  RandomParams p;
  const RandomSource noise(p, 0.1, 1);
  Simulator sim(noise);
  sim.get_mutable_context().SetRandomSeed(11);
  sim.AdvanceTo(0.12);
  const double first = noise.EvalOutput(sim.get_mutable_context(), "y")[0];
  sim.AdvanceTo(0.19);
  EXPECT_EQ(noise.EvalOutput(sim.get_mutable_context(), "y")[0], first);
  sim.AdvanceTo(0.21);
  EXPECT_NE(noise.EvalOutput(sim.get_mutable_context(), "y")[0], first);
}

TEST(RandomSource, BadParametersAreNamed) {
  RandomParams p;
  p.stddev = -1;
  EXPECT_THAT([&] { RandomSource r(p, 1e-3, 1, 0.0, "current_noise"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("current_noise: stddev = -1, must be >= 0")));
  p = RandomParams{};
  p.distribution = RandomParams::Distribution::kUniform;
  p.lower = 1;
  p.upper = 1;
  EXPECT_THAT([&] { RandomSource r(p, 1e-3, 1); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                       HasSubstr("needs finite lower < upper")));
}

}  // namespace
}  // namespace blocksim
