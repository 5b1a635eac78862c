#pragma once
// What the SQLite stores of studies and tunings share (study_database.h, tuning_database.h): a
// file opened for one writer at a time (an advisory lock, released when it closes or its process
// dies; a second opener is refused naming the process that holds it), statements that throw
// naming the file, and a table of (key, value) settings that says which study a file holds.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace blocksim {

/// A prepared statement, finalized on scope exit. Errors throw std::runtime_error naming the file.
class SqliteStatement {
 public:
  SqliteStatement(sqlite3* db, const std::string& sql, const std::string& path);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  void Bind(int i, const std::string& text);
  void Bind(int i, std::int64_t v);
  void Bind(int i, double v);  // NaN is stored as NULL (SQLite has no NaN)
  /// True while there is a row to read.
  bool Step();
  std::string Text(int c) const;
  std::int64_t Int(int c) const;
  double Real(int c) const;  // NULL reads as NaN

 private:
  void Check(int rc);
  [[noreturn]] void Fail(const char* what) const;
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// `name` in double quotes, for column names in SQL.
std::string QuotedName(const std::string& name);

class SqliteFile {
 public:
  using Settings = std::vector<std::pair<std::string, std::string>>;

  /// Locks and opens (or creates) `path`. Throws std::runtime_error naming the file when it
  /// cannot, and when another SqliteFile holds it (naming that process; `in_use_hint` says what
  /// to do instead).
  SqliteFile(const std::string& path, const std::string& in_use_hint);
  ~SqliteFile();
  SqliteFile(const SqliteFile&) = delete;
  SqliteFile& operator=(const SqliteFile&) = delete;

  void Exec(const std::string& sql) const;
  /// The tables there are, by name.
  std::vector<std::string> Tables() const;
  std::vector<std::string> ColumnsOf(const std::string& table) const;
  /// The tables there are (none: a new file), read before anything is written and shown to
  /// `check`, which throws to refuse the file as it is; then the journal becomes WAL (a commit is
  /// one append, and a killed writer leaves the last committed state).
  std::vector<std::string> CheckTables(
      const std::function<void(const std::vector<std::string>&)>& check) const;
  /// The settings stored in `table` (key, value) against `settings`: one line per difference
  /// ("\n  key: database 'A', study 'B'"), empty when they agree.
  std::string SettingsDifferences(const std::string& table, const Settings& settings,
                                  const std::string& what) const;
  /// Creates `table` (key, value) holding `settings` (in the caller's transaction).
  void CreateSettings(const std::string& table, const Settings& settings) const;

  sqlite3* db() const { return db_; }
  const std::string& path() const { return path_; }

 private:
  void Close();
  std::string path_;
  sqlite3* db_ = nullptr;
  int lock_fd_ = -1;  // holds the advisory lock on the file
};

/// "a, b, c".
std::string JoinList(const std::vector<std::string>& names);

}  // namespace blocksim
