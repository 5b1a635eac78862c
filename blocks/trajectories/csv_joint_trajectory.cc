#include "blocks/trajectories/csv_joint_trajectory.h"

#include <algorithm>

#include "blocks/primitives/csv_table.h"

namespace blocksim {

CsvJointTrajectory::CsvJointTrajectory(const std::string& path, std::string name)
    : JointTrajectory(std::move(name)) {
  const CsvTable table = ReadCsvTable(path);
  const int tc = table.ColumnIndex("t"), q1 = table.ColumnIndex("q1"), q2 = table.ColumnIndex("q2");
  if (table.num_rows() < 2) {
    throw std::invalid_argument("'" + path + "': a reference needs at least 2 rows, it has " +
                                std::to_string(table.num_rows()));
  }
  table.CheckIncreasing(tc);
  has_velocity_ = table.HasColumn("dq1") || table.HasColumn("dq2");
  const int dq1 = has_velocity_ ? table.ColumnIndex("dq1") : -1;  // both or neither
  const int dq2 = has_velocity_ ? table.ColumnIndex("dq2") : -1;
  t_ = table.columns[tc];
  const std::size_t n = t_.size();
  for (std::size_t r = 0; r < n; ++r) q_.emplace_back(table.columns[q1][r], table.columns[q2][r]);
  for (std::size_t r = 0; r < n; ++r) {
    if (has_velocity_) {
      dq_.emplace_back(table.columns[dq1][r], table.columns[dq2][r]);
    } else {
      const std::size_t a = r == 0 ? 0 : r - 1, b = r + 1 == n ? r : r + 1;
      dq_.push_back((q_[b] - q_[a]) / (t_[b] - t_[a]));  // finite differences
    }
  }
}

JointReference CsvJointTrajectory::Eval(double t) const {
  if (t < t_.front()) return {q_.front(), Eigen::Vector2d::Zero()};
  if (t >= t_.back()) return {q_.back(), Eigen::Vector2d::Zero()};
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin()) - 1;
  const double s = (t - t_[i]) / (t_[i + 1] - t_[i]);
  return {q_[i] + s * (q_[i + 1] - q_[i]), dq_[i] + s * (dq_[i + 1] - dq_[i])};
}

}  // namespace blocksim
