#pragma once
// The finite differences behind Linearize and LinearizePeriodicMap (linearize.cc), and the
// judgement of their error: internal to the analysis, not installed API.
#include <functional>
#include <string>
#include <vector>

#include "framework/analysis/linearize.h"

namespace blocksim::internal {

/// The Jacobian of f at z by central differences; `error` gets each entry's error estimate.
Matrix CentralDifferences(const std::function<Vector(const Vector&)>& f, const Vector& z, int rows,
                          double relative_step, Matrix* error);

/// One block of a model's matrices with its error estimates and its rows' and columns' names.
struct Block {
  const Matrix* value;
  const Matrix* error;
  const std::vector<std::string>* rows;
  const std::vector<std::string>* cols;
  const char* row_what;
  const char* col_what;
};

/// Sets m.error_estimate, m.worst_entry and m.trusted from the blocks.
void Judge(LinearModel& m, const std::vector<Block>& blocks, const LinearizeOptions& options);

/// Refuses a point (m.x0, m.u0) or a value f0 there (entries named by f_names) that is not finite.
void CheckFinitePoint(const char* what, const LinearModel& m, const Vector& f0,
                      const std::vector<std::string>& f_names);

}  // namespace blocksim::internal
