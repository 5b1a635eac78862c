#pragma once
// The finite differences behind Linearize and LinearizePeriodicMap (linearize.cc), and the
// judgement of their error: internal to the analysis, not installed API.
#include <functional>
#include <string>
#include <vector>

#include "framework/analysis/linearize.h"

namespace blocksim::internal {

/// The Jacobian of f at z by central differences, with each entry's error estimate and the
/// part of it that is rounding.
struct Differences {
  Matrix value, error, rounding;
};
Differences CentralDifferences(const std::function<Vector(const Vector&)>& f, const Vector& z,
                               int rows, const LinearizeOptions& options);

/// One block of a model's matrices, at (row0, col0) of the differences, with its rows' and
/// columns' names.
struct Block {
  const Matrix* value;
  Eigen::Index row0, col0;
  const std::vector<std::string>* rows;
  const std::vector<std::string>* cols;
  const char* row_what;
  const char* col_what;
};

/// Sets m.error_estimate, m.worst_entry and m.trusted from the blocks.
void Judge(LinearModel& m, const Differences& d, const std::vector<Block>& blocks,
           const LinearizeOptions& options);

/// Refuses a point (m.x0, m.u0) or a value f0 there (entries named by f_names) that is not finite.
void CheckFinitePoint(const char* what, const LinearModel& m, const Vector& f0,
                      const std::vector<std::string>& f_names);

}  // namespace blocksim::internal
