#pragma once
// Vector types shared by the whole framework: double only, Eigen storage.
#include <Eigen/Dense>

namespace blocksim {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
// Views into the context's contiguous buffers; what block hooks read and write.
using VectorRef = Eigen::Map<Eigen::VectorXd>;
using ConstVectorRef = Eigen::Map<const Eigen::VectorXd>;

}  // namespace blocksim
