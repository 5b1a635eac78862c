#pragma once
#include <string>
#include <vector>

#include "blocks/primitives/csv_table.h"
#include "framework/leaf_system.h"

namespace blocksim {

/// CsvTrajectory   y(t) = linear interpolation of the named columns against the time column;
///                 dy(t) = slope of the segment containing t (right segment at a sample);
///                 before the first / after the last time: held, dy = 0.
///   outputs: y [n], dy [n]
/// Errors name file, line and column: missing file or column, non-numeric cell, a time column
/// that does not increase, no rows.
class CsvTrajectory final : public LeafSystem {
 public:
  CsvTrajectory(const std::string& path, const std::vector<std::string>& value_columns,
                const std::string& time_column = "t", std::string name = "csv_trajectory");

  double start_time() const { return t_.front(); }
  double end_time() const { return t_.back(); }

 private:
  std::size_t Segment(double t) const;
  void CalcY(const LeafContext& c, VectorRef y) const;
  void CalcDy(const LeafContext& c, VectorRef dy) const;

  std::vector<double> t_;
  std::vector<std::vector<double>> values_;  // values_[column][row]
};

}  // namespace blocksim
