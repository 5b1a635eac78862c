#include "diagrams/study_database.h"

#include <sqlite3.h>

#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

namespace blocksim {

namespace {

// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) Fail("prepare");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void Bind(int i, const std::string& text) {
    Check(sqlite3_bind_text(stmt_, i, text.c_str(), -1, SQLITE_TRANSIENT));
  }
  void Bind(int i, std::int64_t v) { Check(sqlite3_bind_int64(stmt_, i, v)); }
  void Bind(int i, double v) {  // NaN is stored as NULL (SQLite has no NaN)
    Check(std::isnan(v) ? sqlite3_bind_null(stmt_, i) : sqlite3_bind_double(stmt_, i, v));
  }
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) Fail("step");
    return false;
  }
  std::string Text(int c) const {
    const unsigned char* t = sqlite3_column_text(stmt_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::int64_t Int(int c) const { return sqlite3_column_int64(stmt_, c); }
  double Real(int c) const {
    return sqlite3_column_type(stmt_, c) == SQLITE_NULL ? NAN : sqlite3_column_double(stmt_, c);
  }

 private:
  void Check(int rc) {
    if (rc != SQLITE_OK) Fail("bind");
  }
  [[noreturn]] void Fail(const char* what) const {
    throw std::runtime_error("database '" + path_ + "': " + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* stmt_ = nullptr;
};

std::string Quoted(const std::string& name) { return "\"" + name + "\""; }

}  // namespace

StudyDatabase::StudyDatabase(const std::string& path, const Study& study) : path_(path) {
  columns_ = study.uncertainty.ColumnNames(2);
  for (const auto& name : Study::OutcomeNames()) columns_.push_back(name);
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot open database '" + path + "': " + why);
  }
  sqlite3_busy_timeout(db_, 10000);
  auto exec = [&](const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string why = error ? error : sqlite3_errmsg(db_);
      sqlite3_free(error);
      sqlite3_close(db_);
      db_ = nullptr;
      throw std::runtime_error("database '" + path + "': " + why);
    }
  };
  // WAL: a commit is one append, and a killed writer leaves the last committed state.
  exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
  std::string samples = "CREATE TABLE IF NOT EXISTS samples (cell TEXT NOT NULL, "
                        "sample_index INTEGER NOT NULL, seed INTEGER NOT NULL";
  for (const auto& c : columns_) samples += ", " + Quoted(c) + (c == "diverged" ? " INTEGER" : " REAL");
  samples += ", reason TEXT NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY (cell, sample_index))";
  exec("BEGIN IMMEDIATE; CREATE TABLE IF NOT EXISTS study (key TEXT PRIMARY KEY, value TEXT NOT "
       "NULL); " + samples + ";");

  // The settings: stored on first use, compared on every later one.
  const auto identity = study.Identity();
  std::map<std::string, std::string> stored;
  {
    Statement read(db_, "SELECT key, value FROM study", path_);
    while (read.Step()) stored[read.Text(0)] = read.Text(1);
  }
  if (stored.empty()) {
    for (const auto& [key, value] : identity) {
      Statement insert(db_, "INSERT INTO study (key, value) VALUES (?, ?)", path_);
      insert.Bind(1, key);
      insert.Bind(2, value);
      insert.Step();
    }
    exec("COMMIT");
    return;
  }
  exec("COMMIT");
  std::string differences;
  for (const auto& [key, value] : identity) {
    const auto found = stored.find(key);
    const std::string theirs = found == stored.end() ? "(none)" : found->second;
    if (theirs != value) {
      differences += "\n  " + key + ": database '" + theirs + "', study '" + value + "'";
    }
  }
  if (!differences.empty()) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("database '" + path + "' holds another study's samples; it differs in:" +
                             differences + "\n(use another --db, or remove the file)");
  }
}

StudyDatabase::~StudyDatabase() { sqlite3_close(db_); }

std::set<std::pair<std::string, std::int64_t>> StudyDatabase::Finished() const {
  std::set<std::pair<std::string, std::int64_t>> done;
  Statement read(db_, "SELECT cell, sample_index FROM samples", path_);
  while (read.Step()) done.emplace(read.Text(0), read.Int(1));
  return done;
}

void StudyDatabase::Insert(const std::string& cell, const MonteCarloResult& result) {
  std::string sql = "INSERT INTO samples (cell, sample_index, seed";
  for (const auto& c : columns_) sql += ", " + Quoted(c);
  sql += ", reason, wall_s) VALUES (?, ?, ?";
  for (std::size_t k = 0; k < columns_.size(); ++k) sql += ", ?";
  sql += ", ?, ?)";
  Statement insert(db_, sql, path_);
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
  for (const auto& c : columns_) sql += ", " + Quoted(c);
  sql += ", reason, wall_s FROM samples ORDER BY cell, sample_index";
  Statement read(db_, sql, path_);
  std::vector<StudyRow> rows;
  while (read.Step()) {
    StudyRow row;
    row.cell = read.Text(0);
    row.sample_index = read.Int(1);
    row.seed = static_cast<std::uint64_t>(read.Int(2));
    for (std::size_t k = 0; k < columns_.size(); ++k) row.values.push_back(read.Real(3 + static_cast<int>(k)));
    row.reason = read.Text(3 + static_cast<int>(columns_.size()));
    row.wall_s = read.Real(4 + static_cast<int>(columns_.size()));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace blocksim
