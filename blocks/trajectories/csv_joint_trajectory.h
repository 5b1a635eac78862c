#pragma once
// CsvJointTrajectory: a user's joint reference from a CSV file, in place of the built-in
// trajectories (columns t, q1 … qn and optionally dq1 … dqn).
#include <string>
#include <vector>

#include "blocks/trajectories/joint_trajectory.h"

namespace blocksim {

/// CsvJointTrajectory   qd(t): linear interpolation of q1 … qn against t; q̇d(t): of dq1 … dqn
///                      when the file has them, else of finite differences of q (central inside,
///                      one-sided at the ends). Before the first time: held at the first row with
///                      q̇d = 0 (the pre-roll); after the last: held at the last with q̇d = 0.
///   outputs: qd [n] [rad], qd_dot [n] [rad/s]   (no direct feedthrough)
/// n is the number of columns q1, q2, … the file has (counted from q1 up). Bad files are
/// rejected naming file, line and column (csv_table.h); a file needs 2 rows.
class CsvJointTrajectory final : public JointTrajectory {
 public:
  explicit CsvJointTrajectory(const std::string& path, std::string name = "reference");
  double start_time() const { return t_.front(); }
  double end_time() const { return t_.back(); }
  bool has_velocity_columns() const { return has_velocity_; }

 private:
  struct Table {
    std::vector<double> t;
    std::vector<Vector> q, dq;
    bool has_velocity = false;
  };
  CsvJointTrajectory(Table table, std::string name);
  static Table Read(const std::string& path);
  void DoEval(double t, VectorRef qd, VectorRef qd_dot) const override;

  std::vector<double> t_;
  std::vector<Vector> q_, dq_;
  bool has_velocity_ = false;
};

}  // namespace blocksim
