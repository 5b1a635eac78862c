// Cache entries: computed once per evaluation for all their readers, recomputed when the time,
// state or inputs change, kept per context, and declared with a checked size.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "framework/leaf_system.h"
#include "framework/simulator.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;

/// a = u², b = u² + v, with u² a cache entry whose computations are counted (test only).
class SharedSquare final : public LeafSystem {
 public:
  SharedSquare() : LeafSystem("square") {
    DeclareInputPort("u", 1);
    DeclareInputPort("v", 1);
    DeclareOutputPort("a", 1, &SharedSquare::CalcA, DirectFeedthrough::On({"u"}));
    DeclareOutputPort("b", 1, &SharedSquare::CalcB, DirectFeedthrough::All());
    square_ = DeclareCacheEntry(1, &SharedSquare::CalcSquare);
  }
  mutable long computations = 0;

 private:
  void CalcSquare(const LeafContext& c, VectorRef y) const {
    ++computations;
    y[0] = c.input(0)[0] * c.input(0)[0];
  }
  void CalcA(const LeafContext& c, VectorRef y) const { y[0] = c.cache(square_)[0]; }
  void CalcB(const LeafContext& c, VectorRef y) const { y[0] = c.cache(square_)[0] + c.input(1)[0]; }
  int square_;
};

/// ẋ = −k x and y = k x, both reading the cache entry k x.
class SharedDecay final : public LeafSystem {
 public:
  explicit SharedDecay(double k) : LeafSystem("decay"), k_(k) {
    DeclareContinuousState(Vector::Ones(1));
    DeclareOutputPort("y", 1, &SharedDecay::CalcY, DirectFeedthrough::None());
    rate_ = DeclareCacheEntry(1, &SharedDecay::CalcRate);
  }
  mutable long computations = 0;

 private:
  void CalcRate(const LeafContext& c, VectorRef r) const {
    ++computations;
    r = k_ * c.continuous_state();
  }
  void CalcY(const LeafContext& c, VectorRef y) const { y = c.cache(rate_); }
  void DoCalcTimeDerivatives(const LeafContext& c, VectorRef xdot) const override {
    xdot = -c.cache(rate_);
  }
  double k_;
  int rate_;
};

class BadCache final : public LeafSystem {
 public:
  BadCache() : LeafSystem("bad_cache") { DeclareCacheEntry(0, &BadCache::Calc); }

 private:
  void Calc(const LeafContext&, VectorRef) const {}
};

TEST(CacheEntry, ComputedOnceForAllItsReadersAndAgainWhenAnInputChanges) {
  SharedSquare square;
  auto context = square.CreateDefaultContext();
  context->FixInputPort(0, Vector::Constant(1, 3.0));
  context->FixInputPort(1, Vector::Constant(1, 1.0));
  EXPECT_EQ(square.EvalOutput(*context, "a")[0], 9.0);
  EXPECT_EQ(square.computations, 1);  // a and b were both computed, from one square
  EXPECT_EQ(square.EvalOutput(*context, "b")[0], 10.0);
  context->FixInputPort(0, Vector::Constant(1, -4.0));
  EXPECT_EQ(square.EvalOutput(*context, "a")[0], 16.0);
  EXPECT_EQ(square.EvalOutput(*context, "b")[0], 17.0);
  EXPECT_EQ(square.computations, 4);  // one per evaluation of the outputs
}

TEST(CacheEntry, EachContextKeepsItsOwnValue) {
  SharedSquare square;
  auto first = square.CreateDefaultContext(), second = square.CreateDefaultContext();
  for (auto* c : {first.get(), second.get()}) c->FixInputPort(1, Vector::Zero(1));
  first->FixInputPort(0, Vector::Constant(1, 2.0));
  second->FixInputPort(0, Vector::Constant(1, 5.0));
  for (int round = 0; round < 2; ++round) {
    EXPECT_EQ(square.EvalOutput(*first, "a")[0], 4.0);
    EXPECT_EQ(square.EvalOutput(*second, "a")[0], 25.0);
  }
}

TEST(CacheEntry, FollowsTheStateOncePerDerivativeEvaluation) {
  SharedDecay decay(2.0);
  Simulator sim(decay);
  sim.AdvanceTo(1.0);
  // The output and the derivative share one computation per evaluation, and each evaluation
  // sees its own stage state: x(1) = e^(−2) as RK4 at 10 kHz gives it.
  EXPECT_EQ(decay.computations, sim.integrator_stats().derivative_evaluations);
  EXPECT_NEAR(sim.get_context().continuous_state()[0], std::exp(-2.0), 1e-12);
}

TEST(CacheEntry, NonPositiveSizeIsNamed) {
  try {
    BadCache bad;
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad_cache: cache entry size 0, must be > 0"));
  }
}

}  // namespace
}  // namespace blocksim
