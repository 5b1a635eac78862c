#include "blocks/primitives/csv_trajectory.h"

#include <algorithm>

namespace blocksim {

CsvTrajectory::CsvTrajectory(const std::string& path, const std::vector<std::string>& value_columns,
                             const std::string& time_column, std::string name)
    : LeafSystem(std::move(name)) {
  if (value_columns.empty()) ThrowInvalid("needs at least one value column");
  const CsvTable table = ReadCsvTable(path);
  const int tc = table.ColumnIndex(time_column);
  table.CheckIncreasing(tc);
  t_ = table.columns[tc];
  for (const auto& column : value_columns) values_.push_back(table.columns[table.ColumnIndex(column)]);
  const int n = static_cast<int>(value_columns.size());
  DeclareOutputPort("y", n, &CsvTrajectory::CalcY, DirectFeedthrough::None());
  DeclareOutputPort("dy", n, &CsvTrajectory::CalcDy, DirectFeedthrough::None());
}

// Index i of the segment [t_i, t_i+1] holding t; requires at least two rows.
std::size_t CsvTrajectory::Segment(double t) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - t_.begin() - 1));
  return std::min(i, t_.size() - 2);
}

void CsvTrajectory::CalcY(const LeafContext& c, VectorRef y) const {
  const double t = c.time();
  for (Eigen::Index j = 0; j < y.size(); ++j) {
    const auto& v = values_[j];
    if (t_.size() == 1 || t <= t_.front()) {
      y[j] = v.front();
    } else if (t >= t_.back()) {
      y[j] = v.back();
    } else {
      const std::size_t i = Segment(t);
      const double s = (t - t_[i]) / (t_[i + 1] - t_[i]);
      y[j] = v[i] + s * (v[i + 1] - v[i]);  // linear interpolation
    }
  }
}

void CsvTrajectory::CalcDy(const LeafContext& c, VectorRef dy) const {
  const double t = c.time();
  for (Eigen::Index j = 0; j < dy.size(); ++j) {
    if (t_.size() == 1 || t < t_.front() || t >= t_.back()) {
      dy[j] = 0.0;
    } else {
      const std::size_t i = Segment(t);
      dy[j] = (values_[j][i + 1] - values_[j][i]) / (t_[i + 1] - t_[i]);
    }
  }
}

}  // namespace blocksim
