#pragma once
// Reading numeric CSV files (a header row of names, then rows of numbers), with errors that
// name the file, the line and the column.
#include <string>
#include <string_view>
#include <vector>

namespace blocksim {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;  // columns[c][row]
  std::vector<unsigned> row_lines;           // file line of each row, for messages

  std::size_t num_rows() const { return row_lines.size(); }
  /// Index of the column named `name`; throws naming the file and the columns it has.
  int ColumnIndex(const std::string& name) const;
  bool HasColumn(const std::string& name) const;
  /// Throws unless column `c` strictly increases from row to row (a time column).
  void CheckIncreasing(int c) const;
};

/// Reads `path` with fast-cpp-csv-parser's line reader. Every cell must be a finite number and
/// every row must have as many cells as the header; blank lines are skipped.
CsvTable ReadCsvTable(const std::string& path);
/// The same from text in memory; `name` stands for the file in messages (tests, fuzzing).
CsvTable ParseCsvTable(const std::string& name, std::string_view text);

}  // namespace blocksim
