#include "diagrams/study_database.h"

#include <cmath>
#include <stdexcept>

namespace blocksim {

StudyDatabase::StudyDatabase(const std::string& path, const Study& study)
    : file_(path, "one study at a time per database (wait for it, or use another --db)"),
      path_(path) {
  Open(study);
}

void StudyDatabase::Open(const Study& study) {
  columns_ = study.uncertainty.ColumnNames(study.num_joints());
  for (const auto& name : study.OutcomeNames()) columns_.push_back(name);
  // Read only, before anything is written: a file that is not ours (not SQLite, or another
  // program's tables) is refused as it is, and so is another study's database.
  const std::vector<std::string> tables = file_.CheckTables([&](const auto& found) {
    if (!found.empty()) CheckExisting(study, found);
  });
  if (tables.empty()) CreateTables(study);
}

void StudyDatabase::CheckExisting(const Study& study,
                                  const std::vector<std::string>& tables) const {
  const std::vector<std::string> study_columns = file_.ColumnsOf("study");
  const std::vector<std::string> sample_columns = file_.ColumnsOf("samples");
  if (tables != std::vector<std::string>{"samples", "study"} ||
      study_columns != std::vector<std::string>{"key", "value"} || sample_columns.size() < 5 ||
      sample_columns[0] != "cell" || sample_columns[1] != "sample_index") {
    throw std::runtime_error("'" + path_ + "' is not a blocksim study database (its tables: " +
                             JoinList(tables) + "); it was left as it is: use another --db");
  }
  if (const std::string differences = file_.SettingsDifferences("study", study.Identity(), "study");
      !differences.empty()) {
    throw std::runtime_error("database '" + path_ +
                             "' holds another study's samples; it differs in:" + differences +
                             "\n(use another --db, or remove the file)");
  }
  std::vector<std::string> expected = {"cell", "sample_index", "seed"};
  expected.insert(expected.end(), columns_.begin(), columns_.end());
  expected.insert(expected.end(), {"reason", "wall_s"});
  if (sample_columns != expected) {
    throw std::runtime_error("database '" + path_ + "': its samples table has the columns " +
                             JoinList(sample_columns) + ", this study's are " + JoinList(expected));
  }
}

// A new database: its tables and the study's settings, in one transaction.
void StudyDatabase::CreateTables(const Study& study) {
  std::string samples =
      "CREATE TABLE samples (cell TEXT NOT NULL, sample_index INTEGER NOT NULL, "
      "seed INTEGER NOT NULL";
  for (const auto& c : columns_)
    samples += ", " + QuotedName(c) + (c == "diverged" ? " INTEGER" : " REAL");
  samples += ", reason TEXT NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY (cell, sample_index))";
  file_.Exec("BEGIN IMMEDIATE; " + samples + ";");
  file_.CreateSettings("study", study.Identity());
  file_.Exec("COMMIT");
}

StudyDatabase::~StudyDatabase() = default;

std::set<std::pair<std::string, std::int64_t>> StudyDatabase::Finished() const {
  std::set<std::pair<std::string, std::int64_t>> done;
  SqliteStatement read(file_.db(), "SELECT cell, sample_index FROM samples", path_);
  while (read.Step()) done.emplace(read.Text(0), read.Int(1));
  return done;
}

void StudyDatabase::Insert(const std::string& cell, const MonteCarloResult& result) {
  std::string sql = "INSERT INTO samples (cell, sample_index, seed";
  for (const auto& c : columns_) sql += ", " + QuotedName(c);
  sql += ", reason, wall_s) VALUES (?, ?, ?";
  for (std::size_t k = 0; k < columns_.size(); ++k) sql += ", ?";
  sql += ", ?, ?)";
  SqliteStatement insert(file_.db(), sql, path_);
  int i = 1;
  insert.Bind(i++, cell);
  insert.Bind(i++, result.index);
  // SQLite integers are signed: the seed's 64 bits are stored as they are (read back the same).
  insert.Bind(i++, static_cast<std::int64_t>(result.seed));
  const bool failed = !result.error.empty();
  if (!failed && result.output.values.size() != columns_.size()) {
    throw std::runtime_error("database '" + path_ + "': sample " + std::to_string(result.index) +
                             " of " + cell + " has " + std::to_string(result.output.values.size()) +
                             " values for " + std::to_string(columns_.size()) + " columns");
  }
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (columns_[k] == "diverged") {
      insert.Bind(i++, static_cast<std::int64_t>(failed || result.output.values[k] != 0));
    } else {
      insert.Bind(i++, failed ? NAN : result.output.values[k]);
    }
  }
  insert.Bind(i++, failed ? "error: " + result.error : result.output.note);
  insert.Bind(i++, result.wall_s);
  insert.Step();  // autocommit: its own transaction
}

std::vector<StudyRow> StudyDatabase::Rows() const {
  std::string sql = "SELECT cell, sample_index, seed";
  for (const auto& c : columns_) sql += ", " + QuotedName(c);
  sql += ", reason, wall_s FROM samples ORDER BY cell, sample_index";
  SqliteStatement read(file_.db(), sql, path_);
  std::vector<StudyRow> rows;
  while (read.Step()) {
    StudyRow row;
    row.cell = read.Text(0);
    row.sample_index = read.Int(1);
    row.seed = static_cast<std::uint64_t>(read.Int(2));
    for (std::size_t k = 0; k < columns_.size(); ++k)
      row.values.push_back(read.Real(3 + static_cast<int>(k)));
    row.reason = read.Text(3 + static_cast<int>(columns_.size()));
    row.wall_s = read.Real(4 + static_cast<int>(columns_.size()));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace blocksim
