// The validation's bound against a hand computation: at the bound, k or fewer failures of N have
// probability 1 − confidence, summed here with exact binomial coefficients.
#include "framework/analysis/failure_bound.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace blocksim {
namespace {

double CdfByHand(int n, int k, double p) {
  double sum = 0, choose = 1;  // C(n, i), built up term by term
  for (int i = 0; i <= k; ++i) {
    sum += choose * std::pow(p, i) * std::pow(1 - p, n - i);
    choose = choose * (n - i) / (i + 1);
  }
  return sum;
}

TEST(FailureBound, WithoutFailuresIsTheClosedForm) {
  EXPECT_LE(FailureBound(459, 0, 0.99), 0.01);  // N = 459 is the first to earn 1 % at 99 %
  EXPECT_GT(FailureBound(458, 0, 0.99), 0.01);
  EXPECT_NEAR(std::pow(1 - FailureBound(100, 0, 0.95), 100), 0.05, 1e-12);
}

TEST(FailureBound, WithFailuresLeavesOneMinusTheConfidenceBelowIt) {
  for (auto [n, k] : {std::pair{30, 3}, {459, 89}, {459, 6}, {24, 23}}) {
    const double bound = FailureBound(n, k, 0.99);
    EXPECT_NEAR(CdfByHand(n, k, bound), 0.01, 1e-9) << k << " of " << n;
    EXPECT_GT(bound, static_cast<double>(k) / n);
  }
  // The figures, from scipy's Beta quantile: 29.8 % for 3 of 30, 24.1 % for 89 of 459.
  EXPECT_NEAR(FailureBound(30, 3, 0.99), 0.298, 5e-4);
  EXPECT_NEAR(FailureBound(459, 89, 0.99), 0.241, 5e-4);
  EXPECT_EQ(FailureBound(7, 7, 0.99), 1.0);
}

TEST(FailureBound, RefusesCountsAndConfidencesThatMeanNothing) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  EXPECT_THAT([] { FailureBound(0, 0, 0.99); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("0 failures of 0 runs")));
  EXPECT_THAT([] { FailureBound(10, 11, 0.99); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("11 failures of 10 runs")));
  EXPECT_THAT([] { FailureBound(10, 1, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("confidence = 1, must be in (0, 1)")));
}

}  // namespace
}  // namespace blocksim
