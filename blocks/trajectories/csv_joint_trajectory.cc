#include "blocks/trajectories/csv_joint_trajectory.h"

#include <algorithm>

#include "blocks/primitives/csv_table.h"

namespace blocksim {

CsvJointTrajectory::Table CsvJointTrajectory::Read(const std::string& path) {
  const CsvTable table = ReadCsvTable(path);
  const int tc = table.ColumnIndex("t");
  table.ColumnIndex("q1");  // at least one joint; throws naming the columns the file has
  int n = 0;
  while (table.HasColumn("q" + std::to_string(n + 1))) ++n;
  if (table.num_rows() < 2) {
    throw std::invalid_argument("'" + path + "': a reference needs at least 2 rows, it has " +
                                std::to_string(table.num_rows()));
  }
  table.CheckIncreasing(tc);
  Table out;
  for (int j = 1; j <= n; ++j)
    out.has_velocity = out.has_velocity || table.HasColumn("dq" + std::to_string(j));
  std::vector<int> qc, dqc;
  for (int j = 1; j <= n; ++j) {
    qc.push_back(table.ColumnIndex("q" + std::to_string(j)));
    if (out.has_velocity)
      dqc.push_back(table.ColumnIndex("dq" + std::to_string(j)));  // all or none
  }
  out.t = table.columns[tc];
  const std::size_t rows = out.t.size();
  for (std::size_t r = 0; r < rows; ++r) {
    Vector q(n);
    for (int j = 0; j < n; ++j) q[j] = table.columns[qc[j]][r];
    out.q.push_back(q);
  }
  for (std::size_t r = 0; r < rows; ++r) {
    if (out.has_velocity) {
      Vector dq(n);
      for (int j = 0; j < n; ++j) dq[j] = table.columns[dqc[j]][r];
      out.dq.push_back(dq);
    } else {
      const std::size_t a = r == 0 ? 0 : r - 1, b = r + 1 == rows ? r : r + 1;
      out.dq.push_back((out.q[b] - out.q[a]) / (out.t[b] - out.t[a]));  // finite differences
    }
  }
  return out;
}

CsvJointTrajectory::CsvJointTrajectory(const std::string& path, std::string name)
    : CsvJointTrajectory(Read(path), std::move(name)) {}

CsvJointTrajectory::CsvJointTrajectory(Table table, std::string name)
    : JointTrajectory(static_cast<int>(table.q.front().size()), std::move(name)),
      t_(std::move(table.t)),
      q_(std::move(table.q)),
      dq_(std::move(table.dq)),
      has_velocity_(table.has_velocity) {}

void CsvJointTrajectory::DoEval(double t, VectorRef qd, VectorRef qd_dot) const {
  if (t < t_.front()) {
    qd = q_.front();
    qd_dot.setZero();
    return;
  }
  if (t >= t_.back()) {
    qd = q_.back();
    qd_dot.setZero();
    return;
  }
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin()) - 1;
  const double s = (t - t_[i]) / (t_[i + 1] - t_[i]);
  qd = q_[i] + s * (q_[i + 1] - q_[i]);
  qd_dot = dq_[i] + s * (dq_[i + 1] - dq_[i]);
}

}  // namespace blocksim
