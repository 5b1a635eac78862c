#pragma once
// Checks on one closed-loop run of the paper's experiment, shared by the full regression
// (paper_regression_test.cc) and its short code-path set (paper_paths_test.cc).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "diagrams/experiment.h"

namespace blocksim {

/// Every logged value finite, no divergence.
inline void ExpectBoundedAndFinite(const RunResult& r, const std::string& what) {
  EXPECT_FALSE(r.diverged) << what << ": " << r.stop_reason;
  for (const Log* log : {&r.tracking, &r.estimates, &r.w2}) {
    for (std::size_t k = 0; k < log->num_samples(); ++k) {
      ASSERT_TRUE(log->sample(k).allFinite()) << what << " sample " << k;
    }
  }
}

/// Every estimate inside its projection bounds at every sample, and W2 within ±10 rad/s² of its
/// warm start. The bounds of CONTROL.md 4.9, written out here independently of the controller
/// builder.
inline void ExpectEstimatesInsideTheirBounds(const RunResult& r, const std::string& what) {
  const FrictionParams f = FrictionParams::Paper();
  struct Bound {
    std::string column;
    double lo, hi;
  };
  std::vector<Bound> bounds;
  for (int j = 0; j < 2; ++j) {
    const std::string n = std::to_string(j + 1);
    bounds.push_back({"rho2" + n, 0.0, 2.0});
    bounds.push_back({"rho3" + n, -1e5, 1e5});
    bounds.push_back({"sigma0" + n, 0.5 * f.sigma0[j], 2 * f.sigma0[j]});
    bounds.push_back({"sigma1" + n, 0.5 * f.sigma1[j], 2 * f.sigma1[j]});
    bounds.push_back({"sigma2" + n, 0.5 * f.sigma2[j], 2 * f.sigma2[j]});
    bounds.push_back({"theta" + n, 0.5 * f.theta[j], std::min(2 * f.theta[j], 1.0)});
    bounds.push_back({"B_right" + n, 0.0, 0.5});
    bounds.push_back({"B_left" + n, -0.5, 0.0});
    bounds.push_back({"m_right" + n, 0.8, 1.2});
    bounds.push_back({"m_left" + n, 0.8, 1.2});
  }
  for (const Bound& b : bounds) {
    const int c = r.estimates.ColumnIndex(b.column);
    for (std::size_t k = 0; k < r.estimates.num_samples(); ++k) {
      const double v = r.estimates.value(k, c);
      ASSERT_TRUE(v >= b.lo && v <= b.hi)
          << what << " " << b.column << " = " << v << " at t = " << r.estimates.times[k];
    }
  }
  for (int c = 0; c < r.w2.width(); ++c) {
    const double w0 = r.w2.value(0, c);
    for (std::size_t k = 0; k < r.w2.num_samples(); ++k) {
      ASSERT_LE(std::abs(r.w2.value(k, c) - w0), 10.0 + 1e-9)
          << what << " " << r.w2.column_names[c];
    }
  }
}

}  // namespace blocksim
