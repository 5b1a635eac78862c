#pragma once
// A study's results in SQLite: the table `study` holds its settings (key, value), the table
// `samples` one row per finished sample — cell (scenario/variant), sample_index, seed, the
// sampled parameters, the outcome (RMS per joint, largest |e|, diverged), the reason, the wall
// time. Each sample is committed in its own transaction, so a study killed at any moment keeps
// every sample it finished and never leaves a corrupt file; opened again it reports what is
// done, and a database of a study with other settings is refused, naming what differs. One
// StudyDatabase at a time holds a file (an advisory lock, released when it closes or its process
// dies): a second, in this process or another, is refused naming the process that holds it, so
// two studies never run the same samples.
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "diagrams/sqlite_file.h"
#include "diagrams/study.h"

namespace blocksim {

struct StudyRow {
  std::string cell;
  std::int64_t sample_index = 0;
  std::uint64_t seed = 0;
  std::vector<double> values;  // parameters, then Study::OutcomeNames(); NaN where NULL
  std::string reason;
  double wall_s = 0;
};

class StudyDatabase {
 public:
  /// Opens or creates `path` for `study`. Throws std::runtime_error naming the file when it
  /// cannot be opened, is not a study database or is held by another StudyDatabase (naming
  /// that one's process), and listing each differing setting when it holds another study's
  /// samples.
  StudyDatabase(const std::string& path, const Study& study);
  ~StudyDatabase();

  /// The (cell, sample_index) already stored.
  std::set<std::pair<std::string, std::int64_t>> Finished() const;
  /// Stores one sample in its own transaction (an exception's message as its reason).
  void Insert(const std::string& cell, const MonteCarloResult& result);
  /// Every stored row, by cell and index.
  std::vector<StudyRow> Rows() const;
  /// The value columns of a row, in order.
  const std::vector<std::string>& value_columns() const { return columns_; }

 private:
  void Open(const Study& study);
  /// Refuses, unchanged, a file that is not a study database or holds another study.
  void CheckExisting(const Study& study, const std::vector<std::string>& tables) const;
  void CreateTables(const Study& study);

  SqliteFile file_;
  std::string path_;
  std::vector<std::string> columns_;
};

}  // namespace blocksim
