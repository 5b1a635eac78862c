#pragma once
// Per-joint vectors and matrices of the control blocks: n joints at run time, stored inline up
// to kMaxJoints, so that a sample's arithmetic never touches the heap. And M⁻¹ of a mass matrix.
// Matrix-vector products of these sizes use lazyProduct (coefficient by coefficient): the
// general GEMV kernel's dispatch costs more than the arithmetic of 2 joints.
#include <Eigen/Dense>
#include <string>

#include "framework/types.h"

namespace blocksim {

inline constexpr int kMaxJoints = 12;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
using JointMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;

/// "" if a block can hold `num_joints` joints in JointVector / JointMatrix, else the complaint.
inline std::string JointCountProblem(int num_joints) {
  return num_joints >= 1 && num_joints <= kMaxJoints
             ? ""
             : std::to_string(num_joints) + " joints; the control blocks take 1 to " + std::to_string(kMaxJoints);
}

/// M⁻¹ of a symmetric positive-definite mass matrix: for 2 joints the closed form (the same
/// operations as Eigen's fixed-size 2×2 inverse), otherwise by Cholesky.
inline void InvertMassMatrix(const JointMatrix& m, JointMatrix& inverse) {
  const auto n = m.rows();
  if (n == 2) {
    const double inv_det = 1.0 / (m(0, 0) * m(1, 1) - m(1, 0) * m(0, 1));
    inverse.resize(2, 2);
    inverse(0, 0) = m(1, 1) * inv_det;
    inverse(1, 0) = -m(1, 0) * inv_det;
    inverse(0, 1) = -m(0, 1) * inv_det;
    inverse(1, 1) = m(0, 0) * inv_det;
    return;
  }
  inverse = m.llt().solve(JointMatrix::Identity(n, n));
}

/// A column-major n × n matrix carried on a signal (NominalMassMatrix's M_n and g_n).
inline Eigen::Map<const Eigen::MatrixXd> SquareMatrix(ConstVectorRef signal, Eigen::Index n) {
  return Eigen::Map<const Eigen::MatrixXd>(signal.data(), n, n);
}

}  // namespace blocksim
