#pragma once
// RandomSource: noise held over a sample period, reproducible and thread-safe.
#include <cmath>
#include <cstdint>

#include "blocks/primitives/sample_period.h"
#include "framework/leaf_system.h"
#include "framework/random.h"

namespace blocksim {

struct RandomParams {
  enum class Distribution { kGaussian, kUniform };
  Distribution distribution = Distribution::kGaussian;
  double mean = 0, stddev = 1;  // Gaussian
  double lower = 0, upper = 1;  // uniform on [lower, upper)
};

/// RandomSource   y = a fresh sample per element at every t_k = k·period + offset, held over
///                [t_k, t_k+1): Gaussian (mean, stddev) or uniform [lower, upper)
///   outputs: y [n]   (no direct feedthrough)
///   state:   the held samples (discrete)
/// Sample k of element i is a pure function of (the context's seed, this block's path, k, i)
/// (framework/random.h): the same seed gives a bitwise-identical run on any thread, two contexts
/// never share a generator, and two random blocks of one diagram are independent. Seed a run
/// with Context::SetRandomSeed before its first AdvanceTo.
class RandomSource final : public LeafSystem {
 public:
  RandomSource(const RandomParams& params, double period_s, int size, double offset_s = 0.0,
               std::string name = "random")
      : LeafSystem(std::move(name)), p_(params), n_(size), period_(period_s), offset_(offset_s) {
    if (const std::string problem = SamplePeriodProblem(period_s); !problem.empty())
      ThrowInvalid(problem);
    if (size <= 0) ThrowInvalid("size = " + std::to_string(size) + ", must be > 0");
    if (!std::isfinite(offset_s))
      ThrowInvalid("offset_s = " + FormatNumber(offset_s) + ", must be finite");
    if (p_.distribution == RandomParams::Distribution::kGaussian) {
      if (!std::isfinite(p_.mean))
        ThrowInvalid("mean = " + FormatNumber(p_.mean) + ", must be finite");
      if (!(p_.stddev >= 0) || !std::isfinite(p_.stddev)) {
        ThrowInvalid("stddev = " + FormatNumber(p_.stddev) + ", must be >= 0 and finite");
      }
    } else if (!std::isfinite(p_.lower) || !std::isfinite(p_.upper) || !(p_.lower < p_.upper)) {
      ThrowInvalid("lower = " + FormatNumber(p_.lower) + ", upper = " + FormatNumber(p_.upper) +
                   ": needs finite lower < upper");
    }
    DeclareOutputPort("y", n_, &RandomSource::CalcY, DirectFeedthrough::None(),
                      ReadsTimeOrState::kNo);
    DeclareDiscreteState(Vector::Zero(n_));
    DeclarePeriodicDiscreteUpdate(period_s, offset_s, &RandomSource::Draw);
    DeclareInitializationUpdate(&RandomSource::Draw);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.discrete_state(); }
  // The samples of the period containing t (an event time is k·period + offset exactly).
  void Draw(const LeafContext& c, VectorRef next) const {
    const double periods = std::floor((c.time() - offset_) / period_ + 1e-9);
    const auto k = static_cast<std::uint64_t>(static_cast<std::int64_t>(periods));
    const std::uint64_t stream = c.random_stream();
    for (int i = 0; i < n_; ++i) {
      const std::uint64_t index =
          k * static_cast<std::uint64_t>(n_) + static_cast<std::uint64_t>(i);
      next[i] = p_.distribution == RandomParams::Distribution::kGaussian
                    ? p_.mean + p_.stddev * GaussianAt(stream, index)
                    : p_.lower + (p_.upper - p_.lower) * UniformAt(stream, index);
    }
  }
  RandomParams p_;
  int n_;
  double period_, offset_;
};

}  // namespace blocksim
