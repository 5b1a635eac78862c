#pragma once
// CsvJointTrajectory: a user's joint reference from a CSV file, in place of the built-in
// trajectories (columns t, q1, q2 and optionally dq1, dq2).
#include <string>
#include <vector>

#include "blocks/trajectories/joint_trajectory.h"

namespace blocksim {

/// CsvJointTrajectory   qd(t): linear interpolation of q1, q2 against t; q̇d(t): of dq1, dq2 when
///                      the file has them, else of finite differences of q (central inside,
///                      one-sided at the ends). Before the first time: held at the first row with
///                      q̇d = 0 (the pre-roll); after the last: held at the last with q̇d = 0.
///   outputs: qd [2] [rad], qd_dot [2] [rad/s]   (no direct feedthrough)
/// Bad files are rejected naming file, line and column (csv_table.h); a file needs 2 rows.
class CsvJointTrajectory final : public JointTrajectory {
 public:
  explicit CsvJointTrajectory(const std::string& path, std::string name = "reference");
  JointReference Eval(double t) const override;
  double start_time() const { return t_.front(); }
  double end_time() const { return t_.back(); }
  bool has_velocity_columns() const { return has_velocity_; }

 private:

  std::vector<double> t_;
  std::vector<Eigen::Vector2d> q_, dq_;
  bool has_velocity_ = false;
};

}  // namespace blocksim
