#pragma once
// Log: samples recorded by a LogSink during a run (kept in the Context, not in the block), and
// the CSV writer for logs.
#include <cstddef>
#include <string>
#include <vector>

#include "framework/leaf_context.h"
#include "framework/types.h"

namespace blocksim {

struct Log : LeafRecords {
  std::vector<std::string> column_names;
  std::vector<double> times;
  std::vector<double> values;  // row-major: one row of column_names.size() values per sample

  int width() const { return static_cast<int>(column_names.size()); }
  std::size_t num_samples() const { return times.size(); }
  ConstVectorRef sample(std::size_t k) const {
    return ConstVectorRef(values.data() + k * column_names.size(), width());
  }
  double value(std::size_t k, int column) const { return values[k * column_names.size() + column]; }
  /// The column named `name`; throws listing the columns there are.
  int ColumnIndex(const std::string& name) const;
};

/// Writes logs sampled at the same times side by side: a header row "t,<names...>", then one
/// row per sample, full double precision. Writes to a temporary file and renames it, so a
/// failure never leaves a half-written file. Throws naming the path or the mismatching log.
void WriteCsv(const std::string& path, const std::vector<const Log*>& logs);

}  // namespace blocksim
