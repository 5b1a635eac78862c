#pragma once
// Vector types shared by the whole framework: double only, Eigen storage.
#include <Eigen/Dense>

namespace blocksim {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
// Views into the context's contiguous buffers; what block hooks read and write.
using VectorRef = Eigen::Map<Eigen::VectorXd>;
using ConstVectorRef = Eigen::Map<const Eigen::VectorXd>;

/// Calls f(0), …, f(n − 1): a block's per-element loop. Two elements (the paper's arm) run as
/// straight-line code: for a loop of unknown length the compiler adds alias checks and a vector
/// prologue that cost more than a 2-joint block's arithmetic.
template <class F>
inline void ForEachIndex(Eigen::Index n, F&& f) {
  if (n == 2) {
    f(0);
    f(1);
    return;
  }
  for (Eigen::Index j = 0; j < n; ++j) f(j);
}

}  // namespace blocksim
